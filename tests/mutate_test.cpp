// forager mutate (verify/mutate.hpp): the operators, the equivalence
// decision, and the score of the checks and requirements on `fixed`.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/mutate.hpp"
#include "verify/requirements.hpp"
#include "verify/table_chart.hpp"

using namespace forager;
using namespace forager::verify;

namespace {
// The explored graph of `chart`, as a comparable sequence of steps.
std::vector<std::tuple<int, int, std::uint16_t, bool>> steps(const Chart& chart) {
    auto initial = chart.clone();
    initial->restart();
    const ChartFacts f(initial->graph());
    const Graph g = explore(*initial, f);
    std::vector<std::tuple<int, int, std::uint16_t, bool>> out;
    for (const Edge& e : g.edges)
        out.emplace_back(g.nodes[static_cast<std::size_t>(e.from)].leaf, g.nodes[static_cast<std::size_t>(e.to)].leaf, e.v.bits, e.row >= 0);
    return out;
}
} // namespace

// Deleting each row of `fixed`: every one is missed by some check or requirement.
TEST(Mutate, EveryRowOfFixedIsNeeded) {
    const auto chart = make_chart("fixed");
    const MutationRun run = mutate(*chart, 2, {"delete-row"});
    ASSERT_EQ(run.mutants.size(), chart->graph().rows.size());
    for (std::size_t i = 0; i < run.mutants.size(); ++i) {
        EXPECT_EQ(run.mutants[i].graph->rows.size() + 1, chart->graph().rows.size());
        EXPECT_EQ(run.results[i].fate, Fate::killed) << run.mutants[i].what;
    }
    EXPECT_THROW(mutate(*chart, 1, {"delete-rows"}), std::invalid_argument);
}

// An operator's mutant differs from the chart in exactly what it names.
TEST(Mutate, EachMutantChangesOneThing) {
    const auto chart = make_chart("paper");
    const ChartGraph& g = chart->graph();
    std::map<std::string, int> per_op;
    for (const Mutant& m : mutants_of(g)) {
        ++per_op[m.op];
        int differ = 0;
        for (std::size_t r = 0; r < std::min(g.rows.size(), m.graph->rows.size()); ++r)
            differ += g.rows[r].guard_expanded != m.graph->rows[r].guard_expanded || g.rows[r].target != m.graph->rows[r].target;
        if (m.op == "drop-conjunct" || m.op == "negate-literal" || m.op == "add-conjunct" || m.op == "retarget") {
            EXPECT_EQ(differ, 1) << m.what;
            EXPECT_EQ(m.graph->rows.size(), g.rows.size());
        }
        if (m.op == "swap-rows") {
            EXPECT_EQ(differ, 0) << m.what;
            int moved = 0;
            for (std::size_t s = 0; s < g.states.size(); ++s) moved += g.states[s].rows != m.graph->states[s].rows;
            EXPECT_EQ(moved, 1) << m.what;
        }
    }
    // paper's conflicting rows give swaps; fixed's guards of one source never overlap, so it has none
    EXPECT_GT(per_op["swap-rows"], 0);
    EXPECT_EQ(per_op["add-conjunct"], static_cast<int>(g.rows.size()) * 2 * kPredCount);
}

// The whole run on `fixed`: at least 99% of the non-equivalent mutants of
// every operator killed, the survivors exactly those docs/verification.md
// lists with their reasons, each equivalent one exploring exactly as `fixed`
// (an exploration of its own, not the decision's shortcut), and every
// requirement that applies to `fixed` killing some mutant.
TEST(MutateFixed, ScoreSurvivorsEquivalentsAndKillers) {
    const auto chart = make_chart("fixed");
    const MutationRun run = mutate(*chart, 2);
    std::map<std::string, std::array<int, 3>> tally; // killed, equivalent, survived
    std::set<std::string> killers, survivors;
    const auto original = steps(*chart);
    for (std::size_t i = 0; i < run.mutants.size(); ++i) {
        const MutantResult& res = run.results[i];
        ++tally[run.mutants[i].op][static_cast<std::size_t>(res.fate)];
        killers.insert(res.killed_by.begin(), res.killed_by.end());
        if (res.fate == Fate::survived) survivors.insert(run.mutants[i].what);
        if (res.fate == Fate::equivalent) {
            EXPECT_EQ(steps(TableChart(run.mutants[i].graph)), original) << run.mutants[i].what;
        }
    }
    for (const auto& [op, t] : tally) {
        const int judged = t[0] + t[2];
        EXPECT_GE(100.0 * t[0], 99.0 * judged) << op << ": " << t[0] << " of " << judged << " killed";
    }
    std::ifstream doc(std::string(FORAGER_SOURCE_DIR) + "/docs/verification.md");
    std::stringstream text;
    text << doc.rdbuf();
    for (const auto& s : survivors) EXPECT_NE(text.str().find(s), std::string::npos) << "survivor not in docs/verification.md: " << s;
    for (const auto& r : requirements())
        if (!not_applicable(r, "fixed")) {
            EXPECT_TRUE(killers.count(r.id)) << r.id << " kills no mutant";
        }
}
