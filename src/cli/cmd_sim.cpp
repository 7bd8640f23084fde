// forager sim: one mission in the Box2D arena, driven by the real controller.
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "cli/atomic_file.hpp"
#include "cli/commands.hpp"
#include "sim/mission.hpp"
#include "sim/report.hpp"
#include "sim/scenario.hpp"

namespace forager::cli {

Run add_sim(CLI::App& app) {
    auto* cmd = app.add_subcommand("sim", "simulate one mission in the Box2D arena and report it beside Table 2");
    struct Opts {
        sim::MissionOptions mission;
        std::uint64_t seed = 1;
        std::string json;
        std::string scenario;
    };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->mission.chart);
    auto* seed = cmd->add_option("--seed", o->seed, "arena layout, wandering and sensor noise (overrides the scenario's)")
                     ->check(CLI::NonNegativeNumber)
                     ->capture_default_str();
    cmd->add_option("--scenario", o->scenario, "a TOML scenario file (scenarios/*.toml); default: the paper's mission")
        ->check(CLI::ExistingFile);
    // CLI11's number checks let NaN through: a duration must be finite and positive.
    const CLI::Validator seconds(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            return (end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0) ? ""
                                                                                   : "must be a finite number of seconds > 0";
        },
        "SECONDS");
    auto* duration = cmd->add_option("--duration", o->mission.duration_s, "simulated seconds at most (overrides the scenario's)")
                         ->check(seconds)
                         ->capture_default_str();
    cmd->add_option("--trace", o->mission.trace_csv, "write one CSV row per control tick to FILE");
    cmd->add_option("--json", o->json, "also write the report as JSON to FILE");
    return [cmd, o, seed, duration]() -> int {
        if (!cmd->parsed()) return -1;
        const std::uint64_t* seed_override = seed->count() > 0 ? &o->seed : nullptr;
        const sim::Scenario sc = o->scenario.empty() ? sim::default_scenario(o->seed)
                                                     : sim::load_scenario(o->scenario, seed_override);
        if (duration->count() == 0) o->mission.duration_s = sc.duration_s;
        const sim::MissionResult r = sim::run_mission(sc.arena, sc.params, sc.robot, o->mission);
        if (!o->json.empty()) write_file_atomic(o->json, sim::report_json(r).dump(2) + "\n");
        std::cout << sim::format_report(r);
        return 0;
    };
}

} // namespace forager::cli
