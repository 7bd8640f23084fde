// forager monitors: what the run-time monitors watch on a chart
// (docs/assurance.md), one line each: its kind, its name and what it watches,
// with its bound where it has one, read off spec::Monitors itself.
#include <iostream>

#include "cli/commands.hpp"
#include "options/strategy.hpp"
#include "spec/monitors.hpp"
#include "statecharts/charts.hpp"

namespace forager::cli {

namespace {
constexpr double kControlHz = 50; // the simulator's and forager-ev3's rate: fair-timers' one tick
} // namespace

Run add_monitors(CLI::App& app) {
    auto* cmd = app.add_subcommand("monitors", "list the run-time monitors of a chart (docs/assurance.md): the invariants, the "
                                               "requirements that apply to it and the assumptions, each with what it watches");
    struct Opts {
        std::string chart = "fixed";
        std::optional<ExitMode> exit_home;
    };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit_home);
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const auto chart = make_chart(o->chart, o->exit_home.value_or(ExitMode::BackoffTurn));
        const Params params;
        const spec::Monitors m(chart->graph(), params, spec::bounds_of(params, 1.0 / kControlHz));
        std::cout << "forager monitors: chart '" << o->chart << "', " << m.list().size() << " monitors at " << kControlHz << " Hz\n";
        for (const auto& info : m.list())
            std::cout << "  " << spec::kind_name(info.kind) << "  " << info.name << ": " << info.watches << "\n";
        return 0;
    };
}

} // namespace forager::cli
