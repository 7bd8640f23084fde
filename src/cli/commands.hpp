#pragma once
// Each subcommand registers its options on the app and returns the exit code
// when run: 0 success, 1 a finding (a violated check), 2 usage or input error.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

#include "core/chart.hpp"
#include "verify/trace.hpp"

namespace forager::cli {

using Run = std::function<int()>;

// A chart name option shared by the subcommands: --chart paper|fixed.
CLI::Option* add_chart_option(CLI::App& app, std::string& chart);

// The exit-home strategy, which picks the chart's ExitHome submachine:
// --exit-home backoff-turn|edge-follow (the paper's final and first strategies).
CLI::Option* add_exit_home_option(CLI::App& app, std::optional<ExitMode>& exit);

// Reads a JSON trace written by `forager check --trace-dir` (throws, naming the file).
verify::Trace read_trace(const std::string& path, const ChartGraph& g);

} // namespace forager::cli
namespace forager::sim { struct Faults; }
namespace forager::cli {
// Fault injection options shared by sim and sweep: --noise, --drop, --touch-stuck, --imbalance, --battery.
void add_fault_options(CLI::App& app, sim::Faults& faults);

Run add_dot(CLI::App& app);
Run add_summary(CLI::App& app);
Run add_check(CLI::App& app);
Run add_sim(CLI::App& app);
Run add_sweep(CLI::App& app);
Run add_replay(CLI::App& app);
Run add_report(CLI::App& app);

} // namespace forager::cli
