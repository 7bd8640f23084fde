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
//
// The table is the spec layer's so that the checker (verify/requirements.hpp)
// and the run-time monitors (spec/monitors.hpp) read one resolution of it:
// ResolvedRequirement::broken is the one test of a tick against a requirement.
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "spec/bool_expr.hpp"
#include "spec/valuation_set.hpp"

namespace forager::spec {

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

// A requirement on one chart: the leaves in its scope and its response, and
// its condition's valuations per leaf in scope (the condition's state atoms
// read on that leaf).
struct ResolvedRequirement {
    std::vector<bool> scope, response;           // [state]
    std::vector<const ValuationSet*> upon;       // [leaf in scope]; nullptr elsewhere
    std::size_t leaves = 0;                      // leaves in scope
    bool remains = false;                        // the response is "same"
    // Whether a tick from leaf `before` under v into leaf `after` breaks it.
    bool broken(int before, Predicates v, int after) const {
        const auto from = static_cast<std::size_t>(before);
        const auto to = static_cast<std::size_t>(after);
        return scope[from] && !response[to] && !(remains && to == from) && upon[from]->contains(v);
    }
};
// Throws std::invalid_argument on an unknown phase atom. The valuation sets
// are shared (made once per requirement and assignment of its state atoms).
ResolvedRequirement resolve(const Requirement& r, const ChartGraph& g);

} // namespace forager::spec
