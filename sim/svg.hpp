#pragma once
// A mission as a picture: the arena, objects at start and end, and the robot's
// path coloured by its top-level state, with grasps, releases and failures.
#include <string>

#include "sim/recording.hpp"

namespace forager::sim {

// The colour a top-level state is drawn in (shared with the replay page).
const char* state_colour(const std::string& top);

std::string mission_svg(const Recording& rec);

} // namespace forager::sim
