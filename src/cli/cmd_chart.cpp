// forager dot / forager summary: the chart as a drawing or as text.
#include <iostream>

#include "cli/atomic_file.hpp"
#include "cli/commands.hpp"
#include "statecharts/chart.hpp"
#include "statecharts/dot.hpp"

namespace forager::cli {

CLI::Option* add_chart_option(CLI::App& app, std::string& chart) {
    return app.add_option("--chart", chart, "which chart: paper (the negotiators as written) or fixed")
        ->check(CLI::IsMember(chart_names()))
        ->capture_default_str();
}

namespace {
void emit(const std::string& out_path, const std::string& text) {
    if (out_path.empty() || out_path == "-") std::cout << text;
    else write_file_atomic(out_path, text);
}
} // namespace

Run add_dot(CLI::App& app) {
    auto* cmd = app.add_subcommand("dot", "write the chart as a Graphviz drawing (generated from the MSM table)");
    struct Opts { std::string chart = "fixed"; std::string out; };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    cmd->add_option("-o,--output", o->out, "write to FILE instead of standard output");
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        emit(o->out, to_dot(make_chart(o->chart)->graph()));
        return 0;
    };
}

Run add_summary(CLI::App& app) {
    auto* cmd = app.add_subcommand("summary", "print the chart's states, rows and negotiators");
    struct Opts { std::string chart = "fixed"; };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        std::cout << summary(make_chart(o->chart)->graph());
        return 0;
    };
}

} // namespace forager::cli
