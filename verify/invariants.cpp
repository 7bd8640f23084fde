#include "verify/invariants.hpp"

namespace forager::verify {
namespace {

const Node& node(const Graph& g, int n) { return g.nodes[static_cast<std::size_t>(n)]; }
Phase phase_at(const ChartFacts& f, const Graph& g, int n) { return f.phase(node(g, n).leaf); }

bool wanders_holding(const ChartFacts& f, const Graph& g, const Edge& e) {
    return phase_at(f, g, e.to) == Phase::Wander && node(g, e.to).env.holding;
}

bool battery_low_not_home(const ChartFacts& f, const Graph& g, const Edge& e) {
    const int leaf = node(g, e.to).leaf;
    return e.v[Pred::batt_low] && f.advanced(leaf) != AdvancedBehavior::BatteryLow && !f.heads_home[static_cast<std::size_t>(leaf)];
}

bool releases_away(const ChartFacts& f, const Graph& g, const Edge& e) {
    return e.row >= 0 && phase_at(f, g, e.to) == Phase::Release && phase_at(f, g, e.from) != Phase::Release &&
           e.v[Pred::obj] && !e.v[Pred::hive];
}

bool rests_away(const ChartFacts& f, const Graph& g, const Edge& e) {
    return e.row >= 0 && phase_at(f, g, e.to) == Phase::Rest && phase_at(f, g, e.from) != Phase::Rest && !e.v[Pred::hive];
}

// The row that fired would not have fired without the edge.
bool backoff_restarted_by_edge(const ChartFacts& f, const Graph& g, const Edge& e) {
    const auto backing = [](Phase p) { return p == Phase::Backoff || p == Phase::Reverse; };
    if (e.row < 0 || !backing(phase_at(f, g, e.from)) || !backing(phase_at(f, g, e.to))) return false;
    const auto& row = f.g.rows[static_cast<std::size_t>(e.row)];
    Predicates without = e.v;
    without.set(Pred::edge, false);
    return e.v[Pred::edge] && !row.eval(without);
}

} // namespace

const std::vector<Invariant>& invariants() {
    static const std::vector<Invariant> list = {
        {"inv.no-wander-holding", "never wander while holding an object (grasped, still seen, not yet released)",
         "wanders holding an object", wanders_holding, "IS_WANDER(leaf) && e_holding"},
        {"inv.battery-heads-home", "battery low -> on the way home or stopped, within one step",
         "battery low, yet not heading home", battery_low_not_home, "batt_low && !BATTERY_LOW(leaf) && !HOMING(leaf)"},
        {"inv.release-at-hive", "an object is released only when the hive is detected",
         "releases the object away from the hive", releases_away,
         "fired >= 0 && IS_RELEASE(leaf) && !IS_RELEASE(before) && obj && !hive"},
        {"inv.rest-at-home", "rest only at home (hive detected)", "rests away from the hive", rests_away,
         "fired >= 0 && IS_REST(leaf) && !IS_REST(before) && !hive"},
        {"inv.no-backoff-restart-by-edge", "a backoff is never restarted by an edge while already backing off",
         "backs off again because of an edge, mid-backoff", backoff_restarted_by_edge,
         // FIRED_WITHOUT_EDGE: the row's guard with edge forced false
         "fired >= 0 && (IS_BACKOFF(before) || IS_REVERSE(before)) && (IS_BACKOFF(leaf) || IS_REVERSE(leaf)) && edge && "
         "!FIRED_WITHOUT_EDGE"},
    };
    return list;
}

} // namespace forager::verify
