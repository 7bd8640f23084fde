#pragma once
// One self-contained HTML page (no network, no external script) that replays
// a recording: arena, robot, gripper, objects, readings and the active state
// at each tick, with play/pause, speed and a timeline that marks failures.
// `#t=SECONDS` in the address opens it at that time.
#include <string>

#include "sim/recording.hpp"

namespace forager::sim {

std::string replay_html(const Recording& rec);

// A trace written by `forager sim --trace` or by forager-ev3 on a brick (no
// pose) as a recording, without an arena. Throws std::runtime_error naming
// file:line for a malformed row.
Recording recording_from_trace(const std::string& csv_path);

} // namespace forager::sim
