#pragma once
// The environment the checker assumes around the chart: which valuations of
// the predicates can follow which, given what the environment remembers
// (battery latched, work clock, phase timer, gripper). Every assumption is
// named and justified in assumptions(); everything else about the world is
// free. The checker explores only what they admit (verify/explore.hpp), and
// the run-time monitors (spec/monitors.hpp) watch the same functions on every
// tick of a real run, so a proof's premises and what is watched are one text.
#include <array>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

#include "core/phase.hpp"
#include "core/predicates.hpp"

namespace forager::spec {

struct Env {
    bool batt = false;       // battery low has been seen (it never clears)
    bool work = false;       // work time is over (until a rest ends)
    bool work_reset = true;  // the work clock just (re)started: work_over is false now
    bool fresh = true;       // the leaf was just (re-)entered: its timer cannot have elapsed
    bool elapsed = false;    // the leaf's timer has elapsed (until the next transition)
    bool holding = false;    // monitor: a Grasp closed on a seen object, still seen, not yet released

    std::uint8_t bits() const {
        return static_cast<std::uint8_t>(batt | work << 1 | work_reset << 2 | fresh << 3 | elapsed << 4 | holding << 5);
    }
};

// The predicates the world sets (every other one is a clock or a latch): free
// on any tick, constant in livelock's frozen world.
inline constexpr std::array<Pred, 7> kSensors = {Pred::obj,      Pred::edge,     Pred::touch,  Pred::hive,
                                                  Pred::near_hive, Pred::far_edge, Pred::at_home};
std::uint16_t sensor_bits();
// "obj/edge/touch/..." or "obj, edge, touch, ... and at_home" (`last`: the word before the last).
std::string sensor_names(const char* sep, const char* last);

// The ways home on which fair-return lets the robot see the hive: following
// the line it stands on, or (fixed, changes 24-25) steering for it by dead
// reckoning and following the line on the far sensor.
constexpr bool finds_hive(Phase p) { return p == Phase::EdgeFollow || p == Phase::FarFollow || p == Phase::Homing; }

struct Assumption {
    const char* name;
    const char* text; // the assumption and, after "--", why it holds
    // The per-tick form: whether valuation v, presented while a leaf running
    // `phase` is active and the environment remembers e, breaks it. nullptr
    // for an assumption that constrains no single tick (sensors-free; the
    // liveness ones, whose bounded forms are spec/monitors.hpp's).
    bool (*broken)(const Env& e, Phase phase, Predicates v) = nullptr;
    // What the world did on such a tick, in words; `where` is the leaf's path.
    std::string (*what)(const Env& e, Phase phase, Predicates v, const std::string& where) = nullptr;
};
const std::vector<Assumption>& assumptions();
// The assumption named `name`, or nullptr.
const Assumption* find_assumption(const std::string& name);

// The first per-tick assumption, in the order of assumptions(), that v breaks;
// nullptr if v is admissible.
const Assumption* first_broken(const Env& e, Phase phase, Predicates v);
// Can the environment, remembering `e`, present valuation v while the chart's leaf runs `phase`?
inline bool admissible(const Env& e, Phase phase, Predicates v) { return first_broken(e, phase, v) == nullptr; }
// Whether the sensor predicates can hold together: hive implies near_hive.
bool sensors_agree(Predicates v);

// What the environment remembers after a step from a leaf running `before`
// to one running `after` under v (`fired`: a row fired).
Env next_env(const Env& e, Phase before, Phase after, Predicates v, bool fired);

} // namespace forager::spec
