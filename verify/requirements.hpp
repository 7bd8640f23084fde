#pragma once
// The requirements on an explored chart: each of spec/requirements.hpp's
// (the paper's rules in FRET's structured English) tested on every explored
// step (verify/explore.hpp).
#include <string>
#include <vector>

#include "spec/requirements.hpp"
#include "verify/check_result.hpp"
#include "verify/explore.hpp"
#include "verify/model.hpp"

namespace forager::verify {

// The requirements are spec's (spec/requirements.hpp), shared with the
// run-time monitors; the checker names them as its own.
using spec::BoolExpr;
using spec::formal_meaning;
using spec::fret_sentence;
using spec::holds_under;
using spec::in_set;
using spec::is_predicate;
using spec::not_applicable;
using spec::parse_bool_expr;
using spec::print;
using spec::NotFor;
using spec::remains;
using spec::Requirement;
using spec::requirements;
using spec::state_atom_holds;

struct RequirementResult {
    const Requirement* req = nullptr;
    const char* not_applicable = nullptr; // the reason, when it does not apply to this chart
    std::size_t scope_leaves = 0;         // leaves of the chart in its scope
    CheckResult check;                    // name = id; findings: one per leaf in scope that fails it
    bool holds() const { return not_applicable != nullptr || check.holds(); }
};

// Every requirement on one explored chart.
std::vector<RequirementResult> check_requirements(const ChartFacts& f, const Graph& g);

} // namespace forager::verify
