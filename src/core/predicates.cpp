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
    }
    return "?";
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
    // Phase timers only exist while their phase runs: "backoff elapsed" can
    // never be true outside a backoff (an assumption the checker relies on).
    out.set(Pred::rest_over, c.phase == Phase::Rest && c.phase_s >= p.rest_s);
    out.set(Pred::backoff_done, c.phase == Phase::Backoff && c.phase_s >= p.backoff_s);
    out.set(Pred::turn_done, (c.phase == Phase::Turn || c.phase == Phase::Align) && c.phase_s >= p.turn_s);
    out.set(Pred::grip_done,
            (c.phase == Phase::Grasp || c.phase == Phase::Release) && c.phase_s >= p.grip_s);
    out.set(Pred::follow_done, c.phase == Phase::FollowOut && c.phase_s >= p.exit_follow_s);
    return out;
}

} // namespace forager
