#include "spec/monitors.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "spec/invariants.hpp"

namespace forager::spec {
namespace {

constexpr double kEps = 1e-9; // controller times are sums of ticks: compare with room for rounding

const std::string& path(const ChartGraph& g, int s) { return g.states[static_cast<std::size_t>(s)].path; }

// "Search/Wander --'obj'--> Grasp under {obj}" or "in Search/Wander under {edge}".
std::string step_words(const Step& s) {
    if (s.row < 0) return "in " + path(s.g, s.after) + " under {" + to_string(s.v) + "}";
    return path(s.g, s.before) + " --'" + s.g.rows[static_cast<std::size_t>(s.row)].guard + "'--> " + path(s.g, s.after) +
           " under {" + to_string(s.v) + "}";
}

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f s", s);
    return buf;
}

std::uint16_t sensors_of(Predicates v) { return static_cast<std::uint16_t>(v.bits & sensor_bits()); }

} // namespace

const char* kind_name(MonitorKind k) {
    switch (k) {
    case MonitorKind::invariant: return "invariant";
    case MonitorKind::requirement: return "requirement";
    case MonitorKind::assumption: return "assumption";
    }
    return "?";
}

Bounds bounds_of(const Params& p, double tick_s) {
    Bounds b;
    b.tick_s = tick_s;
    b.fair_return_s = p.fair_return_s;
    return b;
}

Monitors::Monitors(const ChartGraph& g, const Params& p, const Bounds& b)
    : g_(g), params_(p), bounds_(b), leaf_(entry_leaf(g, 0)) {
    for (const auto& inv : invariants()) list_.push_back({inv.name, MonitorKind::invariant, inv.title});
    first_req_ = list_.size();
    for (const auto& r : requirements()) {
        if (not_applicable(r, g.name)) continue;
        reqs_.push_back({&r, resolve(r, g)});
        list_.push_back({r.id, MonitorKind::requirement, fret_sentence(r)});
    }
    first_assumption_ = list_.size();
    for (const auto& a : assumptions()) {
        if (!a.broken) continue;
        per_tick_assumptions_.push_back(&a);
        list_.push_back({a.name, MonitorKind::assumption, a.text});
    }
    auto bounded_form = [&](const char* name, std::string watches) {
        list_.push_back({name, MonitorKind::assumption, std::move(watches)});
        return list_.size() - 1;
    };
    fair_timers_ = bounded_form("fair-timers", "a phase timer holds by its length plus one tick (" + seconds(b.tick_s) +
                                                   ") after its leaf is entered, and work_over by work_s (" +
                                                   seconds(p.work_s) + ") plus one tick after the work clock starts");
    fair_return_ = bounded_form("fair-return", "a way home sees the hive within fair_return_s (" + seconds(b.fair_return_s) +
                                                   ") of its first tick following the line or homing (EdgeFollow, FarFollow, Homing)");
    object_kept_ = bounded_form("object-kept", "while an object is held (grasped, seen, not yet released) the gripper light "
                                               "sees it on every tick, except while the gripper opens (Release)");
    frozen_ = bounded_form("frozen-world", "no cycle of transitions that make no progress fires on consecutive ticks "
                                               "(a configuration, leaf and environment, entered again) while " + sensor_names(", ", " and ") +
                                               " stay as they were, the battery fine and work time not over");
}

void Monitors::restore(int leaf, const Env& env) {
    leaf_ = leaf;
    env_ = env;
    tick_ = -1;
    timer_reported_ = work_reported_ = return_reported_ = false;
    return_since_ = -1;
    chain_.clear();
}

std::size_t Monitors::index_of(const std::string& name) const {
    for (std::size_t i = 0; i < list_.size(); ++i)
        if (list_[i].name == name) return i;
    throw std::out_of_range("no run-time monitor '" + name + "'");
}

void Monitors::fire(std::size_t monitor, std::string what, std::vector<Violation>& out) const {
    out.push_back({monitor, tick_, now_, std::move(what)});
}

void Monitors::per_tick(const Step& s, std::vector<Violation>& out) const {
    const auto& invs = invariants();
    for (std::size_t i = 0; i < invs.size(); ++i)
        if (invs[i].broken(s)) fire(i, std::string(invs[i].what) + ": " + step_words(s), out);
    for (std::size_t i = 0; i < reqs_.size(); ++i) {
        const Req& r = reqs_[i];
        if (!r.resolved.broken(s.before, s.v, s.after)) continue;
        fire(first_req_ + i,
             "in " + path(g_, s.before) + " under {" + to_string(s.v) + "} the robot went to " + path(g_, s.after) +
                 (r.resolved.remains ? std::string(", not staying there") : ", not " + std::string(r.req->response)),
             out);
    }
    const Phase before = s.phase_before();
    for (std::size_t i = 0; i < per_tick_assumptions_.size(); ++i) {
        const Assumption& a = *per_tick_assumptions_[i];
        if (a.broken(env_, before, s.v)) fire(first_assumption_ + i, a.what(env_, before, s.v, path(g_, s.before)), out);
    }
}

void Monitors::bounded(const Step& s, const Env& next, double t, std::vector<Violation>& out) {
    const Phase before = s.phase_before();
    // fair-timers: the leaf's timer and the work clock.
    if (const auto timer = timer_of(before); timer && !s.v[*timer] && !timer_reported_ &&
                                              t - entered_t_ > timer_length(*timer, params_) + bounds_.tick_s + kEps) {
        timer_reported_ = true;
        fire(fair_timers_, std::string(pred_name(*timer)) + " still false " + seconds(t - entered_t_) + " after " +
                               path(g_, s.before) + " was entered (its length " + seconds(timer_length(*timer, params_)) + ")",
             out);
    }
    if (!s.v[Pred::work_over] && !work_reported_ && t - work_start_t_ > params_.work_s + bounds_.tick_s + kEps) {
        work_reported_ = true;
        fire(fair_timers_, "work_over still false " + seconds(t - work_start_t_) + " after the work clock started", out);
    }
    // object-kept: the explorer's "holding" lost other than by a release.
    if (env_.holding && !s.v[Pred::obj] && before != Phase::Release)
        fire(object_kept_, "the gripper light lost the object " + step_words(s), out);
    // fair-return: from the way home's first tick on the line (or homing) to the hive.
    if (!heads_home(g_, s.after) || s.v[Pred::hive]) {
        return_since_ = -1;
        return_reported_ = false;
    } else if (return_since_ < 0 && finds_hive(s.phase_after())) {
        return_since_ = t;
    } else if (return_since_ >= 0 && !return_reported_ && t - return_since_ > bounds_.fair_return_s + kEps) {
        return_reported_ = true;
        fire(fair_return_, "no hive " + seconds(t - return_since_) + " after the way home met the line, now in " +
                               path(g_, s.after),
             out);
    }
    // frozen-world: livelock's trap, seen. Transitions fire on consecutive
    // ticks, none of them progress, the sensors as on the tick before, the
    // battery fine and work time not over, and one of them enters a
    // configuration (leaf and environment, the checker's node) the chain has
    // been in: the chart is deterministic, so in a world that stays frozen it
    // goes round that cycle forever.
    const std::uint16_t sensors = sensors_of(s.v);
    const bool chains = s.row >= 0 && !progress_row(g_, s.row) && !s.v[Pred::batt_low] && !s.v[Pred::work_over];
    const Node to{s.after, next.bits()};
    if (!chains) {
        chain_.clear();
    } else {
        if (chain_.empty() || sensors != chain_sensors_) chain_ = {{s.before, env_.bits()}};
        chain_sensors_ = sensors;
        if (std::find(chain_.begin(), chain_.end(), to) != chain_.end()) {
            fire(frozen_, "back in " + path(g_, s.after) + " after " + std::to_string(chain_.size()) +
                              " transitions on consecutive ticks under unchanged {" + to_string(Predicates{sensors}) + "}: " +
                              step_words(s),
                 out);
            chain_ = {to};
        } else {
            chain_.push_back(to);
        }
    }
}

void Monitors::observe(double t, Predicates v, int row, int after, std::vector<Violation>& out) {
    ++tick_;
    now_ = t;
    if (tick_ == 0) entered_t_ = work_start_t_ = t; // the controller's clocks start on its first tick
    const Env next = next_env(env_, g_.states[static_cast<std::size_t>(leaf_)].phase,
                              g_.states[static_cast<std::size_t>(after)].phase, v, row >= 0);
    const Step s{g_, leaf_, after, v, row, next.holding};
    per_tick(s, out);
    bounded(s, next, t, out);
    if (row >= 0) {
        if (s.phase_before() == Phase::Rest && s.phase_after() != Phase::Rest) {
            work_start_t_ = t;
            work_reported_ = false;
        }
        entered_t_ = t;
        timer_reported_ = false;
    }
    env_ = next;
    leaf_ = after;
}

} // namespace forager::spec
