#pragma once
// The paper's rules as requirements, sentence by sentence, in the shape of
// NASA FRET's structured English: "In SCOPE, upon CONDITION, the robot shall
// immediately satisfy RESPONSE". Each is checked on every explored step of a
// chart (verify/explore.hpp) and, in the Promela export, as an ltl claim.
//
// Formal meaning (FRET's "in scope, upon, immediately", over ticks): for
// every reachable configuration whose active leaf is in SCOPE and every
// admissible valuation satisfying CONDITION, the leaf the chart is in after
// that tick is in RESPONSE. In LTL over the ticks: G((scope ∧ condition) → X response).
//
// SCOPE and RESPONSE are sets of leaves written as boolean expressions over
// state atoms: "Search/AvoidEdges" (the leaf is that state or inside it, the
// path from the top), "@Turn" (the leaf runs that phase). The RESPONSE "same"
// is FRET's "remain": the leaf after the tick is the leaf before it. CONDITION is a
// boolean expression over the predicates (core/predicates.hpp) and, where a
// mode matters, state atoms read on the leaf before the tick ("batt_low &&
// !BatteryLow": low battery seen outside Battery Low).
#include <string>
#include <vector>

#include "verify/bool_expr.hpp"
#include "verify/check_result.hpp"
#include "verify/explore.hpp"
#include "verify/model.hpp"

namespace forager::verify {

// A chart a requirement does not apply to, and why (never skipped silently).
struct NotFor {
    const char* chart;  // "paper"
    const char* reason; // one line
};

struct Requirement {
    const char* id;        // "search.avoid-edge"
    const char* source;    // where it comes from: "paper §3, rule 4" or "docs/fixed-chart.md, change 16"
    const char* sentence;  // the words, quoted
    const char* scope;     // state set: where the requirement is in force
    const char* condition; // predicates: what the robot senses on the tick
    const char* response;  // state set: where the robot is after the tick
    const char* gloss;     // the response in words, for the FRET sentence: "be avoiding the line"
    std::vector<NotFor> not_for;
};

// Every requirement, in the order the report lists them.
const std::vector<Requirement>& requirements();

// "In Search/Wander, upon edge && !batt_low, the robot shall immediately be avoiding the line
// (Search/AvoidEdges || Search/Avoid)."
std::string fret_sentence(const Requirement& r);
// "G((scope) && (condition) -> X (response))".
std::string formal_meaning(const Requirement& r);

// Whether the response is "same" (the robot stays in its state).
bool remains(const Requirement& r);

// The reason `r` does not apply to the chart named `chart`, or nullptr.
const char* not_applicable(const Requirement& r, const std::string& chart);

// Whether one state atom ("Search/AvoidEdges", "@Turn") holds for state s of
// g. Throws std::invalid_argument on an unknown phase.
bool state_atom_holds(const std::string& atom, const ChartGraph& g, int s);
// Whether the state-set expression `set` holds for state s of g. Throws
// std::invalid_argument on an unknown phase atom.
bool in_set(const BoolExpr& set, const ChartGraph& g, int s);
// Whether a condition's atom is a predicate (else it is a state atom).
bool is_predicate(const std::string& atom);
// Whether the condition holds under v with the leaf `leaf` of g active before
// the tick. Throws std::invalid_argument on an unknown phase.
bool holds_under(const BoolExpr& condition, const ChartGraph& g, int leaf, Predicates v);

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
