#include "spec/environment.hpp"

namespace forager::spec {

bool sensors_agree(Predicates v) { return !v[Pred::hive] || v[Pred::near_hive]; } // one ultrasonic, two thresholds

std::uint16_t sensor_bits() {
    std::uint16_t b = 0;
    for (Pred p : kSensors) b = static_cast<std::uint16_t>(b | bit(p));
    return b;
}

std::string sensor_names(const char* sep, const char* last) {
    std::string s;
    for (std::size_t i = 0; i < kSensors.size(); ++i) {
        if (i > 0) s += i + 1 == kSensors.size() ? last : sep;
        s += pred_name(kSensors[i]);
    }
    return s;
}

namespace {

// --- the per-tick forms, each with its words ---
bool hive_not_near(const Env&, Phase, Predicates v) { return !sensors_agree(v); }
std::string hive_not_near_what(const Env&, Phase, Predicates, const std::string& where) {
    return "hive without near_hive in " + where;
}

bool battery_unlatched(const Env& e, Phase, Predicates v) { return e.batt && !v[Pred::batt_low]; }
std::string battery_unlatched_what(const Env&, Phase, Predicates, const std::string& where) {
    return "batt_low cleared after it was seen, in " + where;
}

bool work_clock_broken(const Env& e, Phase, Predicates v) {
    return (e.work && !v[Pred::work_over]) || (e.work_reset && v[Pred::work_over]);
}
std::string work_clock_what(const Env& e, Phase, Predicates v, const std::string& where) {
    if (e.work && !v[Pred::work_over]) return "work_over cleared before a rest ended, in " + where;
    return "work_over held on the tick the work clock restarted, in " + where;
}

// The first timer that holds outside its own phase, if any.
std::optional<Pred> foreign_timer(Phase phase, Predicates v) {
    const auto own = timer_of(phase);
    for (Pred t : kTimers)
        if (v[t] && own != t) return t;
    return std::nullopt;
}
bool timer_out_of_phase(const Env&, Phase phase, Predicates v) { return foreign_timer(phase, v).has_value(); }
std::string timer_out_of_phase_what(const Env&, Phase phase, Predicates v, const std::string& where) {
    return std::string(pred_name(*foreign_timer(phase, v))) + " held in " + where;
}

std::optional<Pred> any_timer(Predicates v) {
    for (Pred t : kTimers)
        if (v[t]) return t;
    return std::nullopt;
}
bool timer_at_entry(const Env& e, Phase, Predicates v) { return e.fresh && any_timer(v).has_value(); }
std::string timer_at_entry_what(const Env&, Phase, Predicates v, const std::string& where) {
    return std::string(pred_name(*any_timer(v))) + " held on the tick " + where + " was entered";
}

bool timer_went_back(const Env& e, Phase phase, Predicates v) {
    const auto timer = timer_of(phase);
    return timer && e.elapsed && !v[*timer];
}
std::string timer_went_back_what(const Env&, Phase phase, Predicates, const std::string& where) {
    return std::string(pred_name(*timer_of(phase))) + " went false again in " + where + " after it had elapsed";
}

} // namespace

const std::vector<Assumption>& assumptions() {
    static const std::vector<Assumption> list = {
        {"sensors-free", "obj, edge, touch, hive, near_hive, far_edge and at_home take any value on any tick -- the world is "
                         "arbitrary: objects, lines, obstacles and the hive can appear anywhere, together or not, and "
                         "dead reckoning can put the hive anywhere"},
        {"hive-is-near", "hive implies near_hive -- both read the one ultrasonic distance, 50 cm below 100 cm (a "
                         "scenario may not set them the other way round)",
         hive_not_near, hive_not_near_what},
        {"battery-latched", "once batt_low holds it holds forever -- the controller latches it, because the voltage "
                            "recovers as soon as the motors stop",
         battery_unlatched, battery_unlatched_what},
        {"work-until-rest", "once work_over holds it holds until a rest ends, and it is false on the tick after -- "
                            "the work clock only restarts when a rest ends and 300 s cannot pass in one tick",
         work_clock_broken, work_clock_what},
        {"timers-own-phase", "backoff_done, turn_done, grip_done, rest_over, follow_done, run_over, reverse_done hold only "
                             "while their phase runs (Backoff, Turn/Align, Grasp/Release, Rest, FollowOut, Straight/Homing, Reverse) -- the controller computes them "
                             "from the leaf's own timer",
         timer_out_of_phase, timer_out_of_phase_what},
        {"timers-start-false", "a timer is false on the tick its leaf is (re-)entered -- the timer restarts on "
                               "every transition and 20 ms is far below 1 s",
         timer_at_entry, timer_at_entry_what},
        {"timers-monotone", "once a phase timer has elapsed it stays elapsed until the next transition -- time does "
                            "not run backwards",
         timer_went_back, timer_went_back_what},
        {"fair-timers", "(liveness, deadlock) a running timer eventually elapses, and work time eventually ends -- "
                        "time passes"},
        {"fair-return", "(liveness) a robot that keeps returning eventually sees the hive while following the line "
                        "or homing (EdgeFollow, FarFollow, Homing) -- the hive stands on the line the robot follows, and "
                        "homing steers for it"},
        {"object-kept", "(liveness) a grasped object stays in the gripper until released -- section 4: the gripper "
                        "is designed so that the object is not lost"},
        {"frozen-world", "(livelock) a trap is a cycle of transitions that fire tick after tick while obj, edge, "
                         "touch, hive, near_hive, far_edge and at_home stay constant, battery fine and work time not over -- a maneuver that "
                         "completes (a full backoff or turn) moves the robot and changes what it senses"},
    };
    return list;
}

const Assumption* find_assumption(const std::string& name) {
    for (const auto& a : assumptions())
        if (name == a.name) return &a;
    return nullptr;
}

const Assumption* first_broken(const Env& e, Phase phase, Predicates v) {
    for (const auto& a : assumptions())
        if (a.broken && a.broken(e, phase, v)) return &a;
    return nullptr;
}

Env next_env(const Env& e, Phase before, Phase after, Predicates v, bool fired) {
    Env n;
    n.batt = v[Pred::batt_low];
    const bool rest_ended = fired && before == Phase::Rest && after != Phase::Rest;
    n.work = v[Pred::work_over] && !rest_ended;
    n.work_reset = rest_ended;
    n.fresh = fired;
    const auto timer = timer_of(before);
    n.elapsed = !fired && timer && v[*timer];
    // Holding: the gripper closed on an object the gripper sensor still sees.
    n.holding = e.holding && v[Pred::obj];
    if (fired && before == Phase::Grasp) n.holding = v[Pred::obj];
    if (fired && before == Phase::Release) n.holding = false;
    return n;
}

} // namespace forager::spec
