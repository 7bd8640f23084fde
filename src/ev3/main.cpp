// forager-ev3: the checked controller on a LEGO EV3 brick running ev3dev.
// Exit codes: 0 the run ended (duration reached, or SIGINT/SIGTERM/SIGHUP),
// 1 an internal error or the trace could not be written, 2 usage, config or a
// device missing at start, 3 a device failed or vanished while running.
// Whatever ends the run, every motor gets `command` = stop before exit.
#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "ev3/brick.hpp"
#include "ev3/port_config.hpp"
#include "ev3/run_loop.hpp"
#include "ev3/safety.hpp"
#include "ev3/sysfs.hpp"
#include "ev3/trace_file.hpp"
#include "statecharts/charts.hpp"

namespace {

using namespace forager;
using namespace forager::ev3;

int usage_error(const std::string& what) {
    std::cerr << "forager-ev3: error: " << what << "\n";
    return 2;
}

// CLI11's number checks let NaN through.
CLI::Validator positive(double max, const char* unit) {
    return CLI::Validator(
        [max, unit](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0 && v <= max) return "";
            return std::string("must be a number of ") + unit + " in (0, " + std::to_string(static_cast<long>(max)) + "]";
        },
        "NUMBER");
}

const char* signal_name(int sig) {
    switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
    }
}

void print_devices(const std::string& root) {
    for (const char* cls : {"tacho-motor", "lego-sensor"})
        for (const Device& d : list_devices(root, cls))
            std::cout << d.cls << "/" << d.name << "  " << (d.driver.empty() ? "(unreadable)" : d.driver) << "  "
                      << d.port << "\n";
    const std::string battery = root + "/power_supply/lego-ev3-battery";
    std::cout << "power_supply/lego-ev3-battery  " << (is_dir(battery) ? "present" : "missing") << "\n";
}

void print_report(const LoopStats& s, const LoopOptions& o) {
    const double n = s.ticks > 0 ? static_cast<double>(s.ticks) : 1.0;
    std::printf("forager-ev3: %ld ticks in %.2f s at %g Hz, %ld overruns; tick mean %.3f ms, worst %.3f ms "
                "(period %.3f ms); controller mean %.1f us, worst %.1f us\n",
                s.ticks, s.last_t, o.rate_hz, s.overruns, 1e3 * s.tick_total_s / n, 1e3 * s.tick_worst_s,
                1e3 / (o.rate_hz * o.speedup), 1e6 * s.control_total_s / n, 1e6 * s.control_worst_s);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"forager-ev3: the stuff-collecting robot's controller on an EV3 brick (ev3dev)"};
    std::string chart = "fixed";
    std::string root = "/sys/class";
    std::string config;
    std::string trace_path;
    bool list = false;
    std::uint64_t seed = 1;
    LoopOptions loop;
    app.add_option("--chart", chart, "statechart to run")->check(CLI::IsMember(chart_names()))->capture_default_str();
    std::string exit_home = exit_mode_name(ExitMode::BackoffTurn);
    app.add_option("--exit-home", exit_home,
                   "leaving home: backoff-turn (the paper's final strategy) or edge-follow (its first)")
        ->check(CLI::IsMember({exit_mode_name(ExitMode::BackoffTurn), exit_mode_name(ExitMode::EdgeFollow)}))
        ->capture_default_str();
    app.add_option("--duration", loop.duration_s, "stop after this many seconds (default: run until stopped)")
        ->check(positive(1e9, "seconds"));
    app.add_option("--trace", trace_path, "write one CSV row per tick to FILE (the simulator's format)");
    app.add_option("--rate", loop.rate_hz, "control ticks per second")->check(positive(1000, "Hz"))->capture_default_str();
    app.add_option("--speedup", loop.speedup, "run the controller's clock this many times faster (tests only)")
        ->check(positive(1000, "times"))
        ->capture_default_str();
    app.add_option("--seed", seed, "wandering and turn-direction randomness")->capture_default_str();
    app.add_option("--sysfs-root", root, "where ev3dev's sysfs classes are")->capture_default_str();
    app.add_option("--config", config, "port settings, 'key = value' lines (keys as the port flags)");
    app.add_flag("--list", list, "print the devices found and exit");
    std::map<std::string, std::string> port_flags;
    const PortConfig defaults;
    for (const std::string& key : port_keys())
        app.add_option("--" + key, port_flags[key], key.find("polarity") != std::string::npos ? "normal or inversed" : "port")
            ->default_str(get_port(defaults, key))
            ->group("Ports (docs/ev3.md)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usage_error(std::string(e.what()) + " (see forager-ev3 --help)");
    }
    if (list) {
        print_devices(root);
        return 0;
    }

    PortConfig ports;
    Params params;
    params.seed = seed;
    params.exit_home = exit_home == exit_mode_name(ExitMode::EdgeFollow) ? ExitMode::EdgeFollow : ExitMode::BackoffTurn;
    std::unique_ptr<Chart> compiled;
    Brick brick;
    try {
        if (!config.empty()) read_port_config(ports, config);
        for (const std::string& key : port_keys())
            if (app.get_option("--" + key)->count() > 0) {
                try {
                    set_port(ports, key, port_flags[key]);
                } catch (const std::invalid_argument& e) {
                    throw std::invalid_argument(std::string("--") + e.what());
                }
            }
        check_ports(ports);
        compiled = make_chart(chart, params.exit_home);
        brick = find_brick(root, ports);
        arm_emergency_stop(motor_command_paths(brick));
    } catch (const std::exception& e) {
        return usage_error(e.what());
    }
    TraceFile trace;
    if (!trace_path.empty()) {
        try {
            open_trace(trace, trace_path);
        } catch (const std::exception& e) {
            return usage_error(e.what());
        }
    }
    install_safety();

    int rc = 0;
    LoopStats stats;
    std::string ended, error;
    try {
        start_brick(brick);
        Controller controller(std::move(compiled), params);
        std::printf("forager-ev3: chart %s at %g Hz; wheels %s %s, gripper %s; Ctrl-C stops\n", chart.c_str(),
                    loop.rate_hz, brick.left.dev.port.c_str(), brick.right.dev.port.c_str(),
                    brick.gripper.dev.port.c_str());
        std::fflush(stdout);
        const LoopEnd end = run_loop(brick, controller, trace.path.empty() ? nullptr : &trace, loop, stats);
        ended = end == LoopEnd::duration ? "duration reached" : std::string("stopped by ") + signal_name(stop_signal());
    } catch (const SetupError& e) {
        error = e.what();
        rc = 2;
    } catch (const HardwareFault& e) {
        error = std::string(e.what()) + "; motors stopped";
        rc = 3;
    } catch (const std::exception& e) {
        error = std::string(e.what()) + "; motors stopped";
        rc = 1;
    }
    // Motors first, whatever happened; then the words.
    const std::vector<std::string> unstopped = stop_brick(brick);
    if (!error.empty()) std::cerr << "forager-ev3: error: " << error << "\n";
    for (const std::string& f : unstopped) std::cerr << "forager-ev3: could not stop " << f << "\n";
    if (rc == 2) discard_trace(trace); // set-up failed: no run, no trace
    if (!trace.path.empty()) {
        try {
            finish_trace(trace);
        } catch (const std::exception& e) {
            std::cerr << "forager-ev3: error: " << e.what() << "\n";
            if (rc == 0) rc = 1;
        }
    }
    if (stats.ticks > 0 || rc == 0) print_report(stats, loop);
    if (!ended.empty()) std::printf("forager-ev3: %s; motors stopped\n", ended.c_str());
    return rc;
}
