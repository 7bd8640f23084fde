#pragma once
// One mission: the real Controller drives the simulated robot through the same
// Readings -> MotorCommand interface forager-ev3 uses, and the run is measured.
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/params.hpp"
#include "core/phase.hpp"
#include "sim/arena.hpp"
#include "sim/recording.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

// Faults injected between the world and the controller (issue [4/5]): how a
// design degrades when its robot is less than perfect.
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
    // stuck: no delivery while confined for this long, not resting: within
    // stuck_radius (dm) of one place, or never out of the home area (the
    // paper's "stuck and unable to leave the home area")
    double stuck_window_s = 90;
    double stuck_radius = 4.0;
    // stuck, too: on its way home with one object the robot is turned back
    // (starts a backoff) within turn_back_radius (dm) of where that return was
    // turned back before, after being farther than stuck_radius from there: it
    // went round a loop that does not reach the hive (the home pile's Avoid
    // Obstacle, section 4). Turn-backs in one place are the confined shape.
    double turn_back_radius = 1.0;
    // escaped: wholly outside the line for this long. An edge follower that
    // overshoots a 2 cm line head-on swings out and back within a second;
    // leaving the area is staying out.
    double escape_grace_s = 2.0;
    std::string trace_csv;         // one row per control tick, if set
    Faults faults;
    double record_every_s = 0;     // > 0: keep a Recording sampled this often (pictures, replay)
};

struct Failure {
    std::string kind; // stuck, escaped, re-collected, battery-stop
    double t = 0;
    double x = 0, y = 0;
    std::string why; // stuck: which of its shapes, since when ("" for the others)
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

// Stuck's two confined shapes, over (time, position) samples of the stuck
// window: all within `radius` of the first, or all in the home area.
enum class Confinement : std::uint8_t { None, InPlace, AtHome };
Confinement confinement(const std::deque<std::pair<double, Vec>>& recent, const Arena& arena, double radius);

// The loop shape of stuck, one control tick at a time: when this tick closes
// a loop of turn-backs on the way home, the time of the earlier turn-back.
struct TurnBacks {
    struct Place {
        Vec at;
        double t = 0;
        bool left = false; // the robot has been farther than `away` from it since
    };
    int object = -1; // the object carried in this return (-1: none)
    Phase before = Phase::Wander;
    std::vector<Place> places; // where this return was turned back
    std::optional<double> tick(Phase phase, int held, Vec at, double t, double radius, double away);
};

// Throws std::runtime_error if the trace cannot be written.
MissionResult run_mission(const Arena& arena, const Params& params, const RobotSpec& robot, const MissionOptions& opt);

} // namespace forager::sim
