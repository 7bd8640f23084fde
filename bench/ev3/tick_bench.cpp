// forager-ev3-bench TICKS [--trace] [--states] [--monitors] [--chart paper|fixed]:
// runs the controller for TICKS ticks of 20 ms in a scripted world (below),
// with no I/O, so that the instructions of N ticks minus those of
// M ticks, counted by qemu (measure.sh), are the controller's alone. --trace
// also formats each tick's trace row (into memory); --monitors also runs the
// run-time monitors (spec/monitors.hpp) on every tick, only watching (the
// fallback never takes over), so the difference is their cost; --states lists
// how many ticks each state got. Prints the wall time per tick, the heap in
// use and the monitors' violations.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "core/trace_csv.hpp"
#include "spec/monitors.hpp"
#include "statecharts/charts.hpp"

namespace {

// A crude closed-loop world: what the robot sees follows what it does, so a
// run passes through every kind of state (out of the home zone, wander,
// avoid, grasp, homing, the far floor sensor's edge following, straight run,
// release, exit home, rest, battery low) as on a real floor. The wheels'
// tachometers and the gyro count what the last command did, as the robot's
// would, so that the controller's path integration has a path to integrate.
struct Script {
    long i = 0;
    long in_phase = 0; // ticks since the phase changed
    forager::Phase last = forager::Phase::Wander;
    bool holding = false;
    // Hundredths of a degree, in integers: the script's own arithmetic must
    // not be soft-float work counted as the controller's.
    long left_cdeg = 0, right_cdeg = 0, gyro_cdeg = 0;

    // One 20 ms tick of the last command: 0.21 degrees per unit of power (1050
    // a second at full); the gyro turns 5.6 / (2 x 12) = 7/30 of the wheels'
    // difference (5.6 cm wheels, 12 cm track), clockwise when the left is ahead.
    void move(const forager::MotorCommand& m) {
        const long dl = 21L * m.left, dr = 21L * m.right;
        left_cdeg += dl;
        right_cdeg += dr;
        gyro_cdeg += (dl - dr) * 7 / 30;
    }

    forager::Readings next(forager::Phase phase, const forager::MotorCommand& last_cmd) {
        using forager::Phase;
        move(last_cmd);
        in_phase = phase == last ? in_phase + 1 : 0;
        last = phase;
        if (phase == Phase::Grasp) holding = true;
        if (phase == Phase::Release) holding = false;
        forager::Readings r;
        const long k = i++ % 500;
        r.floor_light = (k % 97) < 6 ? 8.0 : 72.0 - static_cast<double>(k % 7); // a black line now and then
        r.far_floor_light = (k % 89) < 6 ? 8.0 : 70.0 - static_cast<double>(k % 5);
        if ((phase == Phase::Straight || phase == Phase::Homing) && in_phase > 50) r.floor_light = r.far_floor_light = 8.0; // reaches the line
        if (phase == Phase::EdgeFollow) r.floor_light = 30.0 + static_cast<double>(k % 20);
        if (phase == Phase::FarFollow) r.far_floor_light = 30.0 + static_cast<double>(k % 20);
        r.gripper_light = holding || (k >= 120 && k < 135) ? 80.0 : 12.0;
        const bool following = phase == Phase::EdgeFollow || phase == Phase::FarFollow;
        r.ultrasonic_cm = following && in_phase > 150 ? 35.0 : 180.0; // the hive
        r.touch = k >= 200 && k < 205;
        r.battery_mv = i < 40000 ? 8000.0 : 6500.0; // low after 800 s
        // Whole degrees, as ev3dev reports them.
        r.left_deg = static_cast<double>(left_cdeg / 100);
        r.right_deg = static_cast<double>(right_cdeg / 100);
        r.gyro_deg = static_cast<double>(gyro_cdeg / 100);
        return r;
    }
};

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: forager-ev3-bench TICKS [--trace] [--states] [--monitors] [--chart paper|fixed]\n");
        return 2;
    }
    const long ticks = std::strtol(argv[1], nullptr, 10);
    bool trace = false;
    bool states = false;
    bool monitors = false;
    std::string chart = "fixed";
    for (int a = 2; a < argc; ++a) {
        if (std::strcmp(argv[a], "--trace") == 0) trace = true;
        else if (std::strcmp(argv[a], "--states") == 0) states = true;
        else if (std::strcmp(argv[a], "--monitors") == 0) monitors = true;
        else if (std::strcmp(argv[a], "--chart") == 0 && a + 1 < argc) chart = argv[++a];
        else {
            std::fprintf(stderr, "forager-ev3-bench: error: unknown argument '%s'\n", argv[a]);
            return 2;
        }
    }
    forager::Controller c(forager::make_chart(chart), forager::Params{});
    // Made only when asked for: the figures without it are the controller's alone.
    std::optional<forager::spec::Monitors> watch;
    if (monitors) watch.emplace(c.chart().graph(), c.params(), forager::spec::bounds_of(c.params(), 0.02));
    std::vector<forager::spec::Violation> fired;
    long violations = 0;
    std::ostringstream rows;
    long moved = 0; // keeps the commands observable
    std::map<std::string, long> visits;
    const auto t0 = std::chrono::steady_clock::now();
    Script script;
    forager::MotorCommand last_cmd;
    for (long i = 0; i < ticks; ++i) {
        const forager::Readings r = script.next(c.clocks().phase, last_cmd);
        const double t = static_cast<double>(i) * 0.02;
        const forager::MotorCommand m = c.tick(r, t);
        last_cmd = m;
        moved += m.left + m.right + m.gripper;
        if (monitors) {
            fired.clear();
            watch->observe(t, c.predicates(), c.fired_row(), c.chart().active().leaf(), fired);
            violations += static_cast<long>(fired.size());
        }
        if (states) ++visits[c.state_path()];
        if (trace) {
            forager::write_trace_row(rows, {t, std::nullopt, r, c.predicates(), c.state_path(), m, ""});
            if (rows.tellp() > 1 << 16) rows.str(""); // bounded memory, like a file
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const struct mallinfo2 mi = mallinfo2();
    std::printf("ticks %ld  wall %.2f us/tick  heap in use %zu bytes  final state %s  (checksum %ld)", ticks,
                ticks > 0 ? us / static_cast<double>(ticks) : 0.0, mi.uordblks + mi.hblkhd, c.state_path().c_str(), moved);
    if (monitors) std::printf("  monitors fired %ld times", violations);
    std::printf("\n");
    for (const auto& [state, n] : visits) std::printf("  %-32s %ld\n", state.c_str(), n);
    return 0;
}
