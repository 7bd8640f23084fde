#pragma once
// Mutation analysis of a compiled chart: systematic edits of its table (not
// hand-picked ones), each run through every check and requirement as a
// TableChart (verify/table_chart.hpp). A mutant is killed when a check or a
// requirement that holds on the chart fails on it; one that is not killed is
// equivalent when its explored behaviour is the chart's (the same step, row
// fired or not and the same configuration after, from every reachable
// configuration under every admissible valuation), decided by the explorer;
// the others survive. Score = killed / (all - equivalent).
#include <memory>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "verify/explore.hpp"

namespace forager::verify {

// The operators, in report order: delete-row, drop-conjunct, negate-literal,
// add-conjunct, retarget, swap-rows.
const std::vector<std::string>& mutation_operators();

struct Mutant {
    std::string op;   // one of mutation_operators()
    std::string what; // "row 6 Search/Wander -> Search/AvoidEdges 'N2 && edge && !batt_low': drop 'edge'"
    std::shared_ptr<const ChartGraph> graph;
};

// Every mutant of g by the operators in `ops` (all when empty), in a fixed
// order (operators, then rows, then terms).
std::vector<Mutant> mutants_of(const ChartGraph& g, const std::vector<std::string>& ops = {});

enum class Fate { killed, equivalent, survived };

struct MutantResult {
    Fate fate = Fate::survived;
    std::vector<std::string> killed_by; // checks and requirements that hold on the chart and fail on the mutant
};

struct MutationRun {
    std::string chart;
    std::vector<Mutant> mutants;
    std::vector<MutantResult> results; // [mutant]
    double seconds = 0;
};

// Every mutant of `chart` by the operators named in `ops` (all when empty),
// `jobs` at a time; the results do not depend on `jobs`. Throws
// std::invalid_argument on an unknown operator.
MutationRun mutate(const Chart& chart, int jobs, const std::vector<std::string>& ops = {});

// Whether the mutant explores exactly as the chart (`explored`: the chart's
// graph): the same step from every reachable configuration under every
// admissible valuation.
bool behaves_alike(const Graph& explored, const ChartGraph& mutant);

} // namespace forager::verify
