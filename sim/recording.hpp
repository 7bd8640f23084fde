#pragma once
// What a mission looked like, sampled for pictures and the replay page: the
// arena, the robot's pose, state and readings, and every object's position.
#include <string>
#include <vector>

#include "sim/arena.hpp"

namespace forager::sim {

struct Frame {
    double t = 0;
    bool has_pose = true; // a trace from a real brick has none
    double x = 0, y = 0, heading = 0;
    int state = 0; // index into Recording::states
    int held = -1;
    double floor_light = 0, gripper_light = 0, ultrasonic_cm = 0, battery_mv = 0;
    bool touch = false;
    std::string predicates;
    int left = 0, right = 0, gripper = 0;
};

struct Event {
    double t = 0;
    double x = 0, y = 0;
    std::string kind; // grasp, release, or a failure kind
};

struct Recording {
    bool has_arena = true;
    Arena arena;
    std::string title;
    std::vector<std::string> states;       // active state paths, first-seen order
    std::vector<Frame> frames;
    std::vector<double> objects;           // per frame, x0 y0 x1 y1 ... (empty without an arena)
    std::vector<Event> events;
    int state_index(const std::string& path);
};

// "Search/AvoidEdges/Backoff" -> "Search"
std::string top_state(const std::string& path);

} // namespace forager::sim
