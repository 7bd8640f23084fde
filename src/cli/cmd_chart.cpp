// forager dot / export / summary: the chart as a drawing, in other tools' formats, or as text.
#include <fstream>
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "cli/commands.hpp"
#include "options/strategy.hpp"
#include "statecharts/charts.hpp"
#include "statecharts/dot.hpp"
#include "statecharts/mermaid.hpp"
#include "statecharts/scxml.hpp"
#include "verify/trace.hpp"

namespace forager::cli {

CLI::Option* add_chart_option(CLI::App& app, std::string& chart) {
    return app.add_option("--chart", chart, "which chart: paper (the negotiators as written), fixed (forager's design) or fixed-v1 (fixed before changes 21-23)")
        ->check(CLI::IsMember(chart_names()))
        ->capture_default_str();
}

std::string chart_for(const CLI::Option& chart_option, const std::string& chart, const std::string& scenario_chart,
                      const std::string& scenario_file) {
    if (chart_option.count() > 0 || scenario_chart.empty()) return chart;
    const auto& names = chart_names();
    if (std::find(names.begin(), names.end(), scenario_chart) == names.end())
        throw std::invalid_argument(scenario_file + ": chart = \"" + scenario_chart + "\" is not a chart of this forager");
    return scenario_chart;
}

namespace {
void emit(const std::string& out_path, const std::string& text) {
    if (out_path.empty() || out_path == "-") std::cout << text;
    else write_file_atomic(out_path, text);
}
} // namespace

verify::Trace read_trace(const std::string& path, const ChartGraph& g) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read trace '" + path + "'");
    try {
        return verify::trace_from_json(nlohmann::json::parse(in), g);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": not a valid trace: " + e.what());
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

Run add_dot(CLI::App& app) {
    auto* cmd = app.add_subcommand("dot", "write the chart as a Graphviz drawing (generated from the MSM table)");
    struct Opts { std::string chart = "fixed"; std::string out; std::string highlight; std::optional<ExitMode> exit; };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit);
    cmd->add_option("-o,--output", o->out, "write to FILE instead of standard output");
    cmd->add_option("--highlight", o->highlight, "colour the path of a counterexample TRACE.json (forager check --trace-dir)");
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const auto chart = make_chart(o->chart, o->exit.value_or(ExitMode::BackoffTurn));
        DotStyle style;
        if (!o->highlight.empty()) {
            const verify::Trace t = read_trace(o->highlight, chart->graph());
            for (const auto& s : t.steps) {
                if (s.row >= 0) style.highlight_rows.push_back(s.row);
                style.highlight_states.push_back(s.leaf);
            }
        }
        emit(o->out, to_dot(chart->graph(), style));
        return 0;
    };
}

Run add_summary(CLI::App& app) {
    auto* cmd = app.add_subcommand("summary", "print the chart's states, rows and negotiators");
    struct Opts { std::string chart = "fixed"; std::optional<ExitMode> exit; };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit);
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        std::cout << summary(make_chart(o->chart, o->exit.value_or(ExitMode::BackoffTurn))->graph());
        return 0;
    };
}

} // namespace forager::cli

namespace forager::cli {

Run add_export(CLI::App& app) {
    auto* cmd = app.add_subcommand("export", "write the chart as SCXML (Qt SCXML runs it) or a Mermaid state diagram (docs/export.md)");
    struct Opts { std::string chart = "fixed"; std::string format; std::string out; std::optional<ExitMode> exit; };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit);
    cmd->add_option("--format", o->format, "scxml (W3C, ECMAScript data model, Boost.MSM's priority) or mermaid (stateDiagram-v2)")
        ->required()
        ->check(CLI::IsMember({"scxml", "mermaid"}));
    cmd->add_option("-o,--output", o->out, "write to FILE instead of standard output");
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const ExitMode exit = o->exit.value_or(ExitMode::BackoffTurn);
        const auto chart = make_chart(o->chart, exit);
        const std::string title = o->chart + ", exit home: " + exit_mode_name(exit);
        emit(o->out, o->format == "scxml" ? to_scxml(chart->graph(), title) : to_mermaid(chart->graph()));
        return 0;
    };
}

} // namespace forager::cli
