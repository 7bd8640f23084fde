// forager sweep: one mission per seed in parallel, one JSON line each, resumable.
// forager report: those lines summarised per chart and scenario.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <thread>

#include "core/atomic_file.hpp"
#include "cli/commands.hpp"
#include "options/numeric.hpp"
#include "options/strategy.hpp"
#include "sim/scenario.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_report.hpp"

namespace forager::cli {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

void draw_progress(const sim::SweepProgress& p) {
    const int width = 30;
    const int filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
    const double eta = p.done ? p.elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.total - p.done) : 0;
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu missions, %.0f s, ETA %.0f s ", filled, "##############################",
                 width - filled, "", p.done, p.total, p.elapsed_s, eta);
    std::fflush(stderr);
}

} // namespace

Run add_sweep(CLI::App& app) {
    auto* cmd = app.add_subcommand("sweep", "run one mission per seed, in parallel, one JSON line each (resumes)");
    auto o = std::make_shared<sim::SweepOptions>();
    cmd->add_option_function<std::string>(
           "--seeds",
           [o](const std::string& v) {
               const auto [a, b] = options::ordered_pair("--seeds", v, '-', 0, std::numeric_limits<long long>::max(), "A-B", "A <= B");
               o->first_seed = static_cast<std::uint64_t>(a);
               o->last_seed = static_cast<std::uint64_t>(b);
           },
           "seed range A-B (inclusive)")
        ->required();
    auto* chart = add_chart_option(*cmd, o->chart);
    auto* scenario = cmd->add_option("--scenario", o->scenario, "a TOML scenario file; default: the paper's mission")->check(CLI::ExistingFile);
    cmd->add_option("--space", o->space, "a search space (spaces/*.toml): each seed runs the world it draws from it (held-out arenas)")
        ->check(CLI::ExistingFile)
        ->excludes(scenario);
    add_duration_option(*cmd, o->duration_s, "simulated seconds per mission (default: the scenario's)");
    cmd->add_option("--jobs", o->jobs, "parallel missions (default: the machine's cores)")->check(options::integer_in(1, 1024));
    add_shard_option(*cmd, o->shard_index, o->shard_count, "I/N: run every N-th seed, starting at the I-th (cluster job arrays)");
    add_fault_options(*cmd, o->faults);
    options::add_wander_option(*cmd, o->wander);
    options::add_exit_home_option(*cmd, o->exit_home);
    cmd->add_option("--out", o->out, "JSON-lines file; seeds already in it are skipped")->required();
    cmd->add_option("--trace-dir", o->trace_dir, "also write each mission's CSV trace as DIR/SEED.csv (forager replay reads them)")
        ->check(CLI::ExistingDirectory);
    return [cmd, o, chart]() -> int {
        if (!cmd->parsed()) return -1;
        if (cmd->count("--jobs") == 0) o->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        if (!o->scenario.empty()) {
            const sim::Scenario sc = sim::load_scenario(o->scenario);
            o->faults = faults_over_scenario(*cmd, sc.faults, o->faults);
            o->chart = chart_for(*chart, o->chart, sc.chart, o->scenario);
        }
        g_stop.store(false);
        auto* previous = std::signal(SIGINT, on_sigint);
        const bool tty = isatty(STDERR_FILENO) != 0;
        std::size_t ran = 0;
        try {
            ran = sim::run_sweep(*o, g_stop, tty ? std::function<void(const sim::SweepProgress&)>(draw_progress) : nullptr);
        } catch (...) {
            std::signal(SIGINT, previous);
            if (tty) std::fprintf(stderr, "\n");
            throw;
        }
        std::signal(SIGINT, previous);
        if (tty) std::fprintf(stderr, "\n");
        std::cerr << "forager sweep: " << ran << " missions written to " << o->out
                  << (g_stop.load() ? " (interrupted: run the same command again to resume)" : "") << "\n";
        return g_stop.load() ? 130 : 0;
    };
}

Run add_report(CLI::App& app) {
    auto* cmd = app.add_subcommand("report", "summarise sweep results per chart and scenario, beside Table 2; a seed in two files counts once, a repeat or a missing shard is named");
    struct Opts {
        std::vector<std::string> files;
        std::string md, svg, goal, assurance;
        bool whole = false;
    };
    auto o = std::make_shared<Opts>();
    cmd->add_option("files", o->files, "JSON-lines files written by forager sweep")->required()->check(CLI::ExistingFile);
    cmd->add_option("--md", o->md, "also write the comparison as a Markdown table to FILE");
    cmd->add_option("--svg", o->svg, "also draw time distributions and failure rates to FILE");
    cmd->add_flag("--whole", o->whole, "exit 1 unless no seed repeats and every sharded sweep has all its shards and seeds (the report and its files are written all the same, as forager check writes its report)");
    cmd->add_option("--goal", o->goal, "also write issue 15's goal table (every rate with its Wilson interval) as Markdown to FILE");
    cmd->add_option("--assurance", o->assurance, "also write the run-time monitors' table (each assumption: missions in which it held throughout, and how they ended) as Markdown to FILE (docs/assurance.md)");
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        sim::SweepMerge merge;
        const auto groups = sim::read_sweeps(o->files, &merge);
        if (!o->md.empty()) write_file_atomic(o->md, sim::format_sweeps_markdown(groups));
        if (!o->svg.empty()) write_file_atomic(o->svg, sim::format_sweeps_svg(groups));
        if (!o->goal.empty()) write_file_atomic(o->goal, sim::format_goal_table(groups));
        if (!o->assurance.empty()) write_file_atomic(o->assurance, sim::format_assurance_markdown(groups));
        std::cout << sim::format_sweeps(groups) << sim::format_assurance(groups);
        // Parts that do not make whole studies: said last (and with --whole in the exit status too).
        const auto problems = sim::merge_problems(merge);
        for (const auto& p : problems) std::cerr << "forager report: " << p << "\n";
        return problems.empty() || !o->whole ? 0 : 1;
    };
}

} // namespace forager::cli
