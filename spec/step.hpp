#pragma once
// One control tick as the invariants and the run-time monitors see it: the
// leaf before and after, the valuation fed, the row that fired. The checker
// makes one of every explored edge (verify/checks.cpp); a running robot makes
// one of every tick (spec/monitors.hpp). With it, the facts of a chart's
// graph both judge a tick by.
#include "core/chart.hpp"
#include "core/predicates.hpp"

namespace forager::spec {

struct Step {
    const ChartGraph& g;
    int before = -1;      // the active leaf before the tick
    int after = -1;       // ... and after it
    Predicates v;         // the valuation of the tick
    int row = -1;         // the row that fired, -1 if none (the chart waits)
    bool holding = false; // after the tick: a grasped object still seen and not yet released (Env::holding)

    Phase phase_before() const { return g.states[static_cast<std::size_t>(before)].phase; }
    Phase phase_after() const { return g.states[static_cast<std::size_t>(after)].phase; }
};

// Whether state s or an enclosing state is a way home (StateInfo::heads_home).
inline bool heads_home(const ChartGraph& g, int s) {
    for (int a = s; a > 0; a = g.states[static_cast<std::size_t>(a)].parent)
        if (g.states[static_cast<std::size_t>(a)].heads_home) return true;
    return false;
}

// The leaf entering state s starts in.
inline int entry_leaf(const ChartGraph& g, int s) {
    while (g.states[static_cast<std::size_t>(s)].composite) s = g.states[static_cast<std::size_t>(s)].initial_child;
    return s;
}

// Whether a row makes progress, which a livelock trap never does: it starts a
// delivery (into Release at the hive), or leaves home to search (from the
// exit or after the rest; not from a grasp or a return given up: a frozen
// cycle through those is a trap).
inline bool progress_row(const ChartGraph& g, int row) {
    const auto& r = g.rows[static_cast<std::size_t>(row)];
    const auto& states = g.states;
    if (states[static_cast<std::size_t>(entry_leaf(g, r.target))].delivers) return true;
    const AdvancedBehavior from = states[static_cast<std::size_t>(r.source)].advanced;
    return states[static_cast<std::size_t>(r.target)].advanced == AdvancedBehavior::Search &&
           (from == AdvancedBehavior::ExitHome || from == AdvancedBehavior::ReturnToHive);
}

} // namespace forager::spec
