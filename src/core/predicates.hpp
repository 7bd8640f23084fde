#pragma once
// The boolean world the chart sees. Every continuous quantity (light, distance,
// voltage, elapsed time) becomes one of these bits outside the chart, so the
// checker can enumerate every input combination the chart can ever receive.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/phase.hpp"
#include "core/params.hpp"
#include "core/readings.hpp"

namespace forager {

enum class Pred : std::uint8_t {
    obj,          // gripper light > 50: object in front of the jaws
    edge,         // floor light < 30: on the black line
    touch,        // bumper pressed
    hive,         // ultrasonic < 50 cm
    near_hive,    // ultrasonic < 100 cm: the hive is near (implied by hive)
    batt_low,     // battery < 7000 mV (latched: never clears once seen)
    work_over,    // 300 s of work since start or since the last rest
    rest_over,    // resting, and 120 s of rest elapsed
    backoff_done, // backing off, and 3 s elapsed
    turn_done,    // turning, and 1 s elapsed
    grip_done,    // grasping or releasing, and the gripper time elapsed
    follow_done,  // leaving home along the line, and exit_follow_s elapsed
    run_over,     // on the straight run home, and straight_max_s elapsed (fixed: blocked)
    reverse_done, // reversing (fixed's short backoff), and reverse_s elapsed
    far_edge,     // far floor light < 30: the line 20 cm ahead, right (issue 23)
    at_home,      // the dead-reckoning estimate puts the hive within at_home_cm (issue 23)
};
inline constexpr int kPredCount = 16;

constexpr std::uint16_t bit(Pred p) { return static_cast<std::uint16_t>(1u << static_cast<unsigned>(p)); }
const char* pred_name(Pred p);
inline constexpr std::array<Pred, kPredCount> kAllPreds = {
    Pred::obj,      Pred::edge,      Pred::touch,     Pred::hive,         Pred::near_hive, Pred::batt_low,
    Pred::work_over, Pred::rest_over, Pred::backoff_done, Pred::turn_done, Pred::grip_done, Pred::follow_done,
    Pred::run_over, Pred::reverse_done, Pred::far_edge, Pred::at_home};

// A valuation of all predicates, one bit each (plain data: copy, compare, hash).
struct Predicates {
    std::uint16_t bits = 0;
    constexpr bool operator[](Pred p) const { return (bits & bit(p)) != 0; }
    constexpr Predicates& set(Pred p, bool v = true) {
        bits = static_cast<std::uint16_t>(v ? (bits | bit(p)) : (bits & ~bit(p)));
        return *this;
    }
    friend constexpr bool operator==(Predicates a, Predicates b) { return a.bits == b.bits; }
    friend constexpr bool operator!=(Predicates a, Predicates b) { return a.bits != b.bits; }
};

// The names of the true predicates, e.g. "obj touch" ("-" when none).
std::string to_string(Predicates p);

// The phase timer predicate a phase runs, if any: sense() sets it from the
// leaf's own timer, and only then; the checker and its Promela export assume
// exactly this table.
std::optional<Pred> timer_of(Phase p);
// How long timer t runs under p (0 for a predicate that is no timer).
double timer_length(Pred t, const Params& p);
// Every phase timer predicate.
inline constexpr std::array<Pred, 7> kTimers = {Pred::backoff_done, Pred::turn_done, Pred::grip_done, Pred::rest_over,
                                                 Pred::follow_done, Pred::run_over, Pred::reverse_done};

// The controller's clocks as the predicates need them.
struct Clocks {
    Phase phase = Phase::Wander; // what the active leaf state is doing
    double phase_s = 0.0;        // time since that leaf was (re-)entered
    double work_s = 0.0;         // time since start or since the last rest ended
    bool battery_was_low = false; // latch
    double hive_cm = 1e9;        // the hive's distance from the jaws by dead reckoning (core/dead_reckoning.hpp)
};

Predicates sense(const Readings& r, const Clocks& c, const Params& p);

} // namespace forager
