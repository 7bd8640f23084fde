// forager sim: one mission in the Box2D arena, driven by the real controller.
#include <iostream>

#include "core/atomic_file.hpp"
#include "cli/commands.hpp"
#include "options/numeric.hpp"
#include "options/strategy.hpp"
#include "sim/mission.hpp"
#include "sim/report.hpp"
#include "sim/replay_html.hpp"
#include "sim/scenario.hpp"
#include "sim/svg.hpp"

namespace forager::cli {

Run add_sim(CLI::App& app) {
    auto* cmd = app.add_subcommand("sim", "simulate one mission in the Box2D arena and report it beside Table 2");
    struct Opts {
        sim::MissionOptions mission;
        std::uint64_t seed = 1;
        std::string json;
        std::string scenario, svg, html;
        std::optional<WanderMode> wander;
        std::optional<ExitMode> exit;
    };
    auto o = std::make_shared<Opts>();
    auto* chart = add_chart_option(*cmd, o->mission.chart);
    auto* seed = cmd->add_option("--seed", o->seed, "arena layout, wandering and sensor noise (overrides the scenario's)")
                     ->check(options::seed())
                     ->capture_default_str();
    cmd->add_option("--scenario", o->scenario, "a TOML scenario file (scenarios/*.toml); default: the paper's mission")
        ->check(CLI::ExistingFile);
    auto* duration = add_duration_option(*cmd, o->mission.duration_s, "simulated seconds at most (overrides the scenario's)")
                         ->capture_default_str();
    cmd->add_option("--trace", o->mission.trace_csv, "write one CSV row per control tick to FILE");
    cmd->add_option("--json", o->json, "also write the report as JSON to FILE");
    add_fault_options(*cmd, o->mission.faults);
    options::add_wander_option(*cmd, o->wander);
    options::add_exit_home_option(*cmd, o->exit);
    cmd->add_option("--svg", o->svg, "draw the arena and the robot's path, coloured by state, to FILE");
    cmd->add_option("--html", o->html, "write a self-contained replay page to FILE (open it in a browser)");
    return [cmd, o, seed, duration, chart]() -> int {
        if (!cmd->parsed()) return -1;
        const std::uint64_t* seed_override = seed->count() > 0 ? &o->seed : nullptr;
        sim::Scenario sc = o->scenario.empty() ? sim::default_scenario(o->seed)
                                                     : sim::load_scenario(o->scenario, seed_override);
        if (duration->count() == 0) o->mission.duration_s = sc.duration_s;
        o->mission.chart = chart_for(*chart, o->mission.chart, sc.chart, o->scenario);
        o->mission.faults = faults_over_scenario(*cmd, sc.faults, o->mission.faults);
        if (o->wander) sc.params.wander = *o->wander;
        if (o->exit) sc.params.exit_home = *o->exit;
        if (!o->svg.empty() || !o->html.empty()) o->mission.record_every_s = 0.1;
        // Every output is checked writable before the mission runs, so a bad path
        // fails before any file is written (the trace is renamed into place as the
        // mission ends, before the pictures and the report are written).
        for (const std::string* out : {&o->mission.trace_csv, &o->svg, &o->html, &o->json})
            if (!out->empty()) check_writable(*out);
        sim::MissionResult r = sim::run_mission(sc.arena, sc.params, sc.robot, o->mission);
        r.recording.title = "forager sim --chart " + o->mission.chart + " --seed " + std::to_string(sc.params.seed) +
                            (o->scenario.empty() ? "" : " --scenario " + o->scenario);
        if (!o->svg.empty()) write_file_atomic(o->svg, sim::mission_svg(r.recording));
        if (!o->html.empty()) write_file_atomic(o->html, sim::replay_html(r.recording));
        if (!o->json.empty()) write_file_atomic(o->json, sim::report_json(r).dump(2) + "\n");
        std::cout << sim::format_report(r);
        return 0;
    };
}

Run add_replay(CLI::App& app) {
    auto* cmd = app.add_subcommand("replay", "turn a trace (forager sim --trace, or forager-ev3 on a brick) into a replay page");
    struct Opts {
        std::string trace, html, scenario;
        std::uint64_t seed = 0;
    };
    auto o = std::make_shared<Opts>();
    cmd->add_option("trace", o->trace, "TRACE.csv")->required()->check(CLI::ExistingFile);
    cmd->add_option("--html", o->html, "the page to write")->required();
    auto* seed = cmd->add_option("--seed", o->seed, "draw the default arena of this seed under a simulated trace")
                     ->check(options::seed());
    auto* scenario = cmd->add_option("--scenario", o->scenario, "draw this scenario's arena under a simulated trace")->check(CLI::ExistingFile);
    seed->excludes(scenario);
    return [cmd, o, seed, scenario]() -> int {
        if (!cmd->parsed()) return -1;
        sim::Recording rec = sim::recording_from_trace(o->trace);
        if (seed->count() > 0 || scenario->count() > 0) {
            const sim::Scenario sc = scenario->count() > 0 ? sim::load_scenario(o->scenario) : sim::default_scenario(o->seed);
            rec.has_arena = true;
            rec.arena = sc.arena;
            rec.arena.objects.clear(); // a trace does not say where they went
        }
        write_file_atomic(o->html, sim::replay_html(rec));
        return 0;
    };
}

} // namespace forager::cli
