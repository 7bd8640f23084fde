#include "ev3/run_loop.hpp"

#include <cmath>
#include <optional>

#include "ev3/mono_clock.hpp"
#include "ev3/safety.hpp"

namespace forager::ev3 {

LoopEnd run_loop(const Brick& brick, Controller& controller, Watch* watch, TraceFile* trace, const LoopOptions& opt,
                 LoopStats& stats) {
    std::string monitors; // the monitors that fired on the tick
    const double period = 1.0 / (opt.rate_hz * opt.speedup); // wall seconds
    const double start = mono_now();
    double slot = 0; // index of the tick now due
    for (;;) {
        if (stop_signal() != 0) return LoopEnd::signal;
        const double w0 = mono_now();
        const double t = (w0 - start) * opt.speedup;
        if (opt.duration_s > 0 && t >= opt.duration_s) return LoopEnd::duration;

        const Readings r = read_brick(brick);
        const double c0 = mono_now();
        const MotorCommand planned = controller.tick(r, t);
        const double c1 = mono_now();
        const MotorCommand cmd = watch ? watch->check(controller, r, t, planned, monitors) : planned;
        const double m1 = mono_now();
        drive_brick(brick, cmd);
        if (trace) append_trace(*trace, {t, std::nullopt, r, controller.predicates(), controller.state_path(), cmd, monitors});
        const double w1 = mono_now();

        ++stats.ticks;
        stats.last_t = t;
        stats.tick_total_s += w1 - w0;
        stats.control_total_s += c1 - c0;
        if (w1 - w0 > stats.tick_worst_s) stats.tick_worst_s = w1 - w0;
        if (c1 - c0 > stats.control_worst_s) stats.control_worst_s = c1 - c0;
        stats.monitor_total_s += m1 - c1;
        if (m1 - c1 > stats.monitor_worst_s) stats.monitor_worst_s = m1 - c1;

        slot += 1;
        if (w1 > start + slot * period) {
            ++stats.overruns;
            slot = std::floor((w1 - start) / period) + 1;
        }
        // A signal other than a stop request must not start the next tick early.
        const double due = start + slot * period;
        while (stop_signal() == 0 && mono_now() < due) sleep_until(due);
    }
}

} // namespace forager::ev3
