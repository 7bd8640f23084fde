#include "core/predicates.hpp"

namespace forager {

const char* pred_name(Pred p) {
    switch (p) {
    case Pred::obj: return "obj";
    case Pred::edge: return "edge";
    case Pred::touch: return "touch";
    case Pred::hive: return "hive";
    case Pred::near_hive: return "near_hive";
    case Pred::batt_low: return "batt_low";
    case Pred::work_over: return "work_over";
    case Pred::rest_over: return "rest_over";
    case Pred::backoff_done: return "backoff_done";
    case Pred::turn_done: return "turn_done";
    case Pred::grip_done: return "grip_done";
    case Pred::follow_done: return "follow_done";
    case Pred::run_over: return "run_over";
    case Pred::reverse_done: return "reverse_done";
    case Pred::far_edge: return "far_edge";
    case Pred::at_home: return "at_home";
    }
    return "?";
}

std::optional<Pred> timer_of(Phase p) {
    switch (p) {
    case Phase::Backoff: return Pred::backoff_done;
    case Phase::Turn:
    case Phase::Align: return Pred::turn_done;
    case Phase::Grasp:
    case Phase::Release: return Pred::grip_done;
    case Phase::Rest: return Pred::rest_over;
    case Phase::FollowOut: return Pred::follow_done;
    case Phase::Straight:
    case Phase::Homing: return Pred::run_over;
    case Phase::Reverse: return Pred::reverse_done;
    default: return std::nullopt;
    }
}

double timer_length(Pred t, const Params& p) {
    switch (t) {
    case Pred::backoff_done: return p.backoff_s;
    case Pred::turn_done: return p.turn_s;
    case Pred::grip_done: return p.grip_s;
    case Pred::rest_over: return p.rest_s;
    case Pred::follow_done: return p.exit_follow_s;
    case Pred::run_over: return p.straight_max_s;
    case Pred::reverse_done: return p.reverse_s;
    default: return 0; // not a timer
    }
}

std::string to_string(Predicates p) {
    std::string s;
    for (Pred q : kAllPreds) {
        if (!p[q]) continue;
        if (!s.empty()) s += ' ';
        s += pred_name(q);
    }
    return s.empty() ? "-" : s;
}

Predicates sense(const Readings& r, const Clocks& c, const Params& p) {
    Predicates out;
    out.set(Pred::obj, r.gripper_light > p.object_light_above);
    out.set(Pred::edge, r.floor_light < p.edge_light_below);
    out.set(Pred::touch, r.touch);
    out.set(Pred::hive, r.ultrasonic_cm < p.hive_cm_below);
    out.set(Pred::near_hive, r.ultrasonic_cm < p.near_hive_cm_below);
    out.set(Pred::batt_low, c.battery_was_low || r.battery_mv < p.battery_low_mv);
    out.set(Pred::work_over, c.work_s >= p.work_s);
    out.set(Pred::far_edge, r.far_floor_light < p.edge_light_below);
    out.set(Pred::at_home, c.hive_cm < p.at_home_cm);
    // Phase timers only exist while their phase runs: "backoff elapsed" can
    // never be true outside a backoff (an assumption the checker relies on).
    if (const auto timer = timer_of(c.phase)) out.set(*timer, c.phase_s >= timer_length(*timer, p));
    return out;
}

} // namespace forager
