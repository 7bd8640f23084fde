// forager sweep: one mission per seed in parallel, one JSON line each, resumable.
// forager report: those lines summarised per chart and scenario.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <regex>
#include <thread>

#include "core/atomic_file.hpp"
#include "cli/commands.hpp"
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
    struct Opts {
        sim::SweepOptions sweep;
        std::string seeds, shard = "1/1";
    };
    auto o = std::make_shared<Opts>();
    cmd->add_option("--seeds", o->seeds, "seed range A-B (inclusive)")->required();
    add_chart_option(*cmd, o->sweep.chart);
    cmd->add_option("--scenario", o->sweep.scenario, "a TOML scenario file; default: the paper's mission")->check(CLI::ExistingFile);
    cmd->add_option("--duration", o->sweep.duration_s, "simulated seconds per mission (default: the scenario's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--jobs", o->sweep.jobs, "parallel missions (default: the machine's cores)")->check(CLI::Range(1, 1024));
    cmd->add_option("--shard", o->shard, "I/N: run every N-th seed, starting at the I-th (cluster job arrays)")->capture_default_str();
    add_fault_options(*cmd, o->sweep.faults);
    cmd->add_option_function<std::string>(
           "--wander", [o](const std::string& v) { o->sweep.wander = v == "random" ? WanderMode::RandomMoves : WanderMode::MotorPower; },
           "strategy: motor-power (the paper's final, default) or random (forward/left/right moves, its first)")
        ->check(CLI::IsMember({"motor-power", "random"}));
    add_exit_home_option(*cmd, o->sweep.exit_home);
    cmd->add_option("--out", o->sweep.out, "JSON-lines file; seeds already in it are skipped")->required();
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        std::smatch m;
        static const std::regex range(R"(^(\d{1,18})-(\d{1,18})$)"), shard(R"(^(\d{1,6})/(\d{1,6})$)");
        if (!std::regex_match(o->seeds, m, range) || std::stoull(m[1]) > std::stoull(m[2]))
            throw std::invalid_argument("--seeds: '" + o->seeds + "' is not A-B with A <= B");
        o->sweep.first_seed = std::stoull(m[1]);
        o->sweep.last_seed = std::stoull(m[2]);
        if (!std::regex_match(o->shard, m, shard) || std::stoi(m[1]) < 1 || std::stoi(m[1]) > std::stoi(m[2]))
            throw std::invalid_argument("--shard: '" + o->shard + "' is not I/N with 1 <= I <= N");
        o->sweep.shard_index = std::stoi(m[1]);
        o->sweep.shard_count = std::stoi(m[2]);
        if (cmd->count("--jobs") == 0) o->sweep.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        g_stop.store(false);
        auto* previous = std::signal(SIGINT, on_sigint);
        const bool tty = isatty(STDERR_FILENO) != 0;
        std::size_t ran = 0;
        try {
            ran = sim::run_sweep(o->sweep, g_stop, tty ? std::function<void(const sim::SweepProgress&)>(draw_progress) : nullptr);
        } catch (...) {
            std::signal(SIGINT, previous);
            if (tty) std::fprintf(stderr, "\n");
            throw;
        }
        std::signal(SIGINT, previous);
        if (tty) std::fprintf(stderr, "\n");
        std::cerr << "forager sweep: " << ran << " missions written to " << o->sweep.out
                  << (g_stop.load() ? " (interrupted: run the same command again to resume)" : "") << "\n";
        return g_stop.load() ? 130 : 0;
    };
}

Run add_report(CLI::App& app) {
    auto* cmd = app.add_subcommand("report", "summarise sweep results per chart and scenario, beside Table 2");
    struct Opts {
        std::vector<std::string> files;
        std::string md, svg;
    };
    auto o = std::make_shared<Opts>();
    cmd->add_option("files", o->files, "JSON-lines files written by forager sweep")->required()->check(CLI::ExistingFile);
    cmd->add_option("--md", o->md, "also write the comparison as a Markdown table to FILE");
    cmd->add_option("--svg", o->svg, "also draw time distributions and failure rates to FILE");
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const auto groups = sim::read_sweeps(o->files);
        if (!o->md.empty()) write_file_atomic(o->md, sim::format_sweeps_markdown(groups));
        if (!o->svg.empty()) write_file_atomic(o->svg, sim::format_sweeps_svg(groups));
        std::cout << sim::format_sweeps(groups);
        return 0;
    };
}

} // namespace forager::cli
