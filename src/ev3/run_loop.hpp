#pragma once
// The fixed-rate control loop: read the sensors, tick the controller, write
// the motors, append the trace row; then sleep until the next tick is due.
#include "core/controller.hpp"
#include "ev3/brick.hpp"
#include "ev3/trace_file.hpp"
#include "ev3/watch.hpp"

namespace forager::ev3 {

struct LoopOptions {
    double rate_hz = 50.0;   // controller ticks per (controller) second
    // The controller's clock runs this many times faster than the wall
    // clock, for tests against a fake tree only; a brick runs at 1.
    double speedup = 1.0;
    double duration_s = 0.0; // controller seconds; 0 runs until a stop signal
};

struct LoopStats {
    long ticks = 0;
    // Ticks that ended after the next one was due. The loop then skips the
    // slots it missed instead of running them back to back.
    long overruns = 0;
    double last_t = 0.0;                              // controller time of the last tick
    double tick_total_s = 0.0, tick_worst_s = 0.0;    // wall time: read + control + write + trace
    double control_total_s = 0.0, control_worst_s = 0.0; // Controller::tick alone
    double monitor_total_s = 0.0, monitor_worst_s = 0.0; // the run-time monitors alone (Watch::check)
};

enum class LoopEnd { duration, signal };

// Runs until the duration is reached or a stop signal arrives. Throws what
// the brick, the controller or the trace throw; `stats` holds the ticks run
// up to then either way. Does not stop the motors: the caller always does.
// `watch` (nullptr: none) checks every tick and may switch to the fallback.
LoopEnd run_loop(const Brick& brick, Controller& controller, Watch* watch, TraceFile* trace, const LoopOptions& opt,
                 LoopStats& stats);

} // namespace forager::ev3
