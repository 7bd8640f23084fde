#pragma once
// What a mission looked like, sampled for pictures and the replay page: the
// arena, the robot's pose, state and readings, and every object's position.
// A brick's trace (no pose) and a checker's counterexample (no readings either)
// become recordings too, so that one page replays all three.
#include <string>
#include <vector>

#include "core/predicates.hpp"
#include "sim/arena.hpp"

namespace forager::sim {

struct Frame {
    double t = 0;           // seconds (a counterexample: its step number)
    bool has_pose = true;   // a trace from a real brick has none
    double x = 0, y = 0, heading = 0;
    int state = 0;          // index into Recording::states
    int held = -1;          // the object in the gripper (-1: none)
    double floor_light = 0, gripper_light = 0, ultrasonic_cm = 0, battery_mv = 0;
    bool touch = false;
    Predicates predicates;  // what the chart was fed on this tick
    int left = 0, right = 0, gripper = 0;
    int row = -1;           // the chart row that fired last, on this tick or before (-1: none yet)
    bool fired = false;     // whether `row` fired on this very tick
};

struct Event {
    double t = 0;
    double x = 0, y = 0;
    std::string kind; // grasp, release, a failure kind, or monitor_event(name)
};

// A run-time monitor's violation as a recording's event kind: "monitor
// object-kept" (the replay page marks these apart from failures).
inline std::string monitor_event(const std::string& monitor) { return "monitor " + monitor; }
inline bool is_monitor_event(const std::string& kind) { return kind.rfind("monitor ", 0) == 0 || kind == "fallback"; }

struct Recording {
    bool has_arena = true;
    bool has_readings = true;              // false: a counterexample, predicates only
    Arena arena;
    std::string title;
    std::vector<std::string> states;       // active state paths, first-seen order
    std::vector<Frame> frames;
    std::vector<double> objects;           // per frame, x0 y0 x1 y1 ... (empty without an arena)
    std::vector<Event> events;
    int cycle_start = -1;                  // a lasso: from frames[cycle_start]'s state the later frames repeat forever (-1: none)
    int state_index(const std::string& path);
};

// "Search/AvoidEdges/Backoff" -> "Search"
std::string top_state(const std::string& path);

} // namespace forager::sim
