// forager check: explore the compiled chart and report every check.
#include <filesystem>
#include <iostream>

#include "core/atomic_file.hpp"
#include "cli/commands.hpp"
#include "options/numeric.hpp"
#include "options/strategy.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/promela.hpp"
#include "verify/report.hpp"

namespace forager::cli {
namespace fs = std::filesystem;

Run add_check(CLI::App& app) {
    auto* cmd = app.add_subcommand("check", "explore the chart under every input and check it (exit 1 on a violation)");
    struct Opts {
        std::string chart = "fixed";
        std::string json, promela, trace_dir;
        int traces = 2;
        std::optional<ExitMode> exit;
    };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit);
    cmd->add_option("--json", o->json, "also write the report as JSON to FILE");
    cmd->add_option("--promela", o->promela,
                    "also write the chart as a Promela model to FILE; SPIN then gives the verdict, so the command "
                    "exits 0 once the model is written (chain it: ... --promela p.pml && spin -a p.pml)");
    cmd->add_option("--trace-dir", o->trace_dir, "write each counterexample as a JSON trace into DIR");
    cmd->add_option("--traces", o->traces, "counterexamples printed per violated check")
        ->check(options::integer_in(0, 10000))
        ->capture_default_str();
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const auto chart = make_chart(o->chart, o->exit.value_or(ExitMode::BackoffTurn));
        const verify::Report report = verify::check_chart(*chart);
        const ChartGraph& g = chart->graph();
        if (!o->json.empty()) write_file_atomic(o->json, verify::report_json(report, g).dump(2) + "\n");
        if (!o->promela.empty()) write_file_atomic(o->promela, verify::to_promela(g));
        if (!o->trace_dir.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(o->trace_dir, ec);
            if (ec) throw std::runtime_error("cannot create '" + o->trace_dir + "': " + ec.message());
            std::vector<const verify::CheckResult*> all;
            for (const auto& c : report.checks) all.push_back(&c);
            for (const auto& q : report.requirements) all.push_back(&q.check);
            // Traces of an earlier run would read as findings of this one.
            for (const auto* c : all)
                for (int i = 1; fs::remove(fs::path(o->trace_dir) / (c->name + "-" + std::to_string(i) + ".json"), ec); ++i) {
                }
            for (const auto* c : all)
                for (std::size_t i = 0; i < c->findings.size(); ++i) {
                    const auto& f = c->findings[i];
                    if (f.trace.steps.empty()) continue;
                    const auto file = std::filesystem::path(o->trace_dir) / (c->name + "-" + std::to_string(i + 1) + ".json");
                    write_file_atomic(file.string(), verify::to_json(f.trace, g, c->name, f.summary).dump(2) + "\n");
                }
        }
        std::cout << verify::format_report(report, g, o->traces);
        // Exporting for SPIN hands the verdict over, so a pipeline can go on.
        if (!o->promela.empty()) return 0;
        return report.holds() ? 0 : 1;
    };
}

} // namespace forager::cli
