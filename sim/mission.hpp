#pragma once
// One mission: the real Controller drives the simulated robot through the same
// Readings -> MotorCommand interface forager-ev3 uses, and the run is measured.
#include <map>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "sim/arena.hpp"
#include "sim/recording.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

struct MissionOptions {
    std::string chart = "fixed";
    double duration_s = 1200;      // 20 minutes: four work cycles and their rests
    double physics_dt = 1.0 / 60;  // fixed Box2D step
    double control_dt = 0.02;      // 50 Hz control ticks
    double stuck_window_s = 90;    // stuck: no delivery while confined for this long ...
    double stuck_radius = 4.0;     // ... within this radius (dm), not resting
    // escaped: wholly outside the line for this long. An edge follower that
    // overshoots a 2 cm line head-on swings out and back within a second;
    // leaving the area is staying out.
    double escape_grace_s = 2.0;
    std::string trace_csv;         // one row per control tick, if set
    double record_every_s = 0;     // > 0: keep a Recording sampled this often (pictures, replay)
};

struct Failure {
    std::string kind; // stuck, escaped, re-collected, battery-stop
    double t = 0;
    double x = 0, y = 0;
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
    bool has(const std::string& kind) const;
};

// Throws std::runtime_error if the trace cannot be written.
MissionResult run_mission(const Arena& arena, const Params& params, const RobotSpec& robot, const MissionOptions& opt);

} // namespace forager::sim
