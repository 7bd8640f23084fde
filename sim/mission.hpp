#pragma once
// One mission: the real Controller drives the simulated robot through the same
// Readings -> MotorCommand interface forager-ev3 uses, and the run is measured.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/predicates.hpp"
#include "sim/arena.hpp"
#include "sim/recording.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

// Faults injected between the world and the controller (sim/parts/faults.hpp):
// how a design degrades when its robot is less than perfect.
struct Faults {
    double noise_scale = 1;          // multiplies the light and ultrasonic noise
    double drop_rate = 0;            // chance a control tick sees the previous readings again
    double touch_stuck_from_s = -1;  // the touch sensor reads pressed from ...
    double touch_stuck_to_s = -1;    // ... to (seconds; off when from < 0)
    double motor_imbalance = 0;      // the right wheel gets (1 - this) of its power
    double battery_start_mv = 0;     // > 0: start from this charge instead of the robot's
    bool any() const {
        return noise_scale != 1 || drop_rate > 0 || touch_stuck_from_s >= 0 || motor_imbalance != 0 || battery_start_mv > 0;
    }
};

// "noise=2 drop=0.1 ..." ("" without faults): names a fault setting in sweeps.
std::string faults_label(const Faults& f);

struct MissionOptions {
    std::string chart = "fixed";
    double duration_s = 1200;      // 20 minutes: three 5-minute work cycles, their returns and rests
    double physics_dt = 1.0 / 60;  // fixed Box2D step
    double control_dt = 0.02;      // 50 Hz control ticks
    // The failure monitors' settings (sim/monitors/stuck.hpp, escaped.hpp).
    // The stuck window and radius are for the default 180 x 120 cm arena: the
    // monitor scales both by the arena's half-perimeter (arena_scale()).
    double stuck_window_s = 90;    // stuck: no delivery while confined for this long, not resting
    double stuck_radius = 4.0;     // stuck in place: within this (dm) of one place
    double turn_back_radius = 1.0; // stuck in a loop: turned back again within this (dm) of an earlier turn-back
    double escape_grace_s = 2.0;   // escaped: wholly outside the line for this long
    std::string trace_csv;         // one row per control tick, if set
    Faults faults;
    double record_every_s = 0;     // > 0: keep a Recording sampled this often (pictures, replay)
    bool keep_predicates = false;  // keep every control tick's predicates (MissionResult::predicates)
};

struct Failure {
    std::string kind; // stuck, escaped, re-collected, battery-stop, lost, undelivered, released-away, battery-away
    double t = 0;
    double x = 0, y = 0;
    std::string why; // stuck: which of its shapes, since when ("" for the others)
};

// A mission property's margin: scaled, dimensionless, negative = violated
// (docs/simulator.md, "Monitors and margins", says each scale).
struct Margin {
    std::string property; // "inside", "no-loss", "no-stuck", "delivers", "released-at-home", "battery-home"
    double value = 0;     // the minimum over the mission (for each property: see its monitor)
    double t = 0;         // when that minimum was first reached (s)
    double since = 0;     // when the story of that minimum began: a stuck robot's confinement or first turn-back of the loop (else = t)
    double x = 0, y = 0;  // where (dm): the robot, or the object concerned
    std::string why;      // one short phrase, e.g. "object 3 wholly over the line"
};

// The properties, in the order MissionResult::margins holds them.
const std::vector<std::string>& property_names();

// The monitors' failure kinds, each with the property whose margin measures
// it (nullptr: none, as for re-collected). Every monitor is built from a row
// of this table (sim/parts/part.cpp refuses any other).
struct FailureKind {
    const char* kind;     // "escaped"
    const char* property; // "inside"
};
const std::vector<FailureKind>& failure_kinds();

// A run-time monitor's first violation (sim/parts/assurance.hpp).
struct Broken {
    std::string monitor; // "object-kept", "inv.rest-at-home", "search.avoid-edge"
    std::string kind;    // "assumption", "invariant", "requirement"
    double t = 0;        // when (s)
    double x = 0, y = 0; // where the robot was (dm)
    std::string what;    // one line
};

struct MissionResult {
    std::string chart;
    std::uint64_t seed = 0;
    std::vector<double> collection_s; // per delivered object: time since the previous delivery (Table 2)
    int delivered = 0;
    int objects = 0;
    int work_cycles = 1;
    int rests = 0;
    double distance_dm = 0;
    std::map<std::string, double> time_in; // top-level state -> seconds
    std::vector<Failure> failures;
    double sim_s = 0;
    double wall_s = 0;
    Recording recording; // when MissionOptions::record_every_s > 0
    std::vector<Margin> margins;        // one per property, property_names() order
    std::vector<int> rows_fired;        // per chart row (ChartGraph::rows index): control ticks on which it fired
    std::vector<Predicates> predicates; // per control tick, when MissionOptions::keep_predicates (the checker's replay)
    std::vector<Broken> broken;         // each run-time monitor's first violation, in the order they happened
    bool has(const std::string& kind) const;
    const Margin* margin(const std::string& property) const; // nullptr if unknown
};

// Runs the mission loop (sim/mission.cpp) with its parts (sim/parts/) and
// failure monitors (sim/monitors/). Throws std::runtime_error if the trace
// cannot be written, std::invalid_argument on a bad reading.
MissionResult run_mission(const Arena& arena, const Params& params, const RobotSpec& robot, const MissionOptions& opt);

} // namespace forager::sim
