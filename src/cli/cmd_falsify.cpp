// forager falsify: search a space of worlds for a mission that violates a
// property, shrink it, measure its flakiness, classify it (docs/falsify.md);
// --replay: re-run scenarios it wrote, or the corpus, against their verdicts.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "falsify/falsify.hpp"
#include "falsify/from_checker.hpp"
#include "falsify/replay.hpp"
#include "falsify/shards.hpp"
#include "options/numeric.hpp"

namespace forager::cli {
namespace {
void draw_progress(const falsify::Progress& p) {
    std::fprintf(stderr, "\r%zu/%zu trials; this trial: %s, %d/%d simulations   ", p.trials_done, p.trials_total, p.stage,
                 p.simulations, p.budget);
    std::fflush(stderr);
}

std::vector<falsify::Method> read_methods(const std::string& list) {
    std::vector<falsify::Method> out;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        const auto m = falsify::method_from(name);
        if (!m) throw CLI::ValidationError("--method", "'" + name + "' is not corners, uniform or cem");
        if (std::find(out.begin(), out.end(), *m) != out.end()) throw CLI::ValidationError("--method", "'" + name + "' is given twice");
        out.push_back(*m);
    }
    if (out.empty()) throw CLI::ValidationError("--method", "no method given");
    return out;
}

// The command as the files' headers quote it: every option that shapes the result.
std::string command_line(const falsify::FalsifyOptions& o, const std::string& methods, bool from_checker) {
    std::ostringstream c;
    c << "forager falsify --chart " << o.chart << " --space " << o.space;
    if (from_checker) c << " --from-checker";
    else c << " --property " << o.properties;
    c << " --budget " << o.budget << " --method " << methods << " --trials " << o.trials << " --seed " << o.seed;
    if (o.duration_s > 0) c << " --time " << o.duration_s;
    if (o.shard_count > 1) c << " --shard " << o.shard_index << "/" << o.shard_count;
    if (o.all) c << " --all";
    c << " --flaky " << o.flaky_seeds << " --shrink-budget " << o.shrink_budget;
    c << " --out " << o.out;
    return c.str();
}

// --merge: the shards' folders as one run's summary (exit 1 when it found a violation, as a run).
int merge_shards(const std::vector<std::string>& dirs) {
    const auto m = falsify::merge_shards(dirs);
    for (const auto& note : m.notes) std::cerr << "forager falsify: " << note << "\n";
    std::cout << falsify::format_summary(m.opt, m.trials, m.failures);
    return m.failures.empty() ? 0 : 1;
}

void add_search_options(CLI::App& cmd, falsify::FalsifyOptions& o, std::string& methods) {
    add_chart_option(cmd, o.chart);
    cmd.add_option("--space", o.space, "a search-space file (spaces/*.toml): a scenario with [min, max] ranges")->check(CLI::ExistingFile);
    cmd.add_option("--property", o.properties, "inside, no-loss, no-stuck, delivers, released-at-home, battery-home or cover:ROW; several with commas");
    cmd.add_option("--budget", o.budget, "simulations per trial")->check(options::integer_in(1, 1000000))->capture_default_str();
    cmd.add_option("--time", o.duration_s, "simulated seconds per mission (default: the space's duration_s)")
        ->check(options::number_in({0.0, 1e7, true}, "seconds"));
    cmd.add_option("--method", methods, "corners, uniform, cem, or several with commas (side by side)")->capture_default_str();
    cmd.add_option("--trials", o.trials, "independent trials per method")->check(options::integer_in(1, 100000))->capture_default_str();
    cmd.add_option("--jobs", o.jobs, "parallel missions (default: the machine's cores)")->check(options::integer_in(1, 1024));
    add_shard_option(cmd, o.shard_index, o.shard_count, "I/N: run trials I, I + N, ... (cluster job arrays)");
    cmd.add_option("--seed", o.seed, "fixes every trial's random stream")->check(options::seed())->capture_default_str();
    cmd.add_flag("--all", o.all, "go on after a trial's first violation, to the budget");
    cmd.add_option("--flaky", o.flaky_seeds, "noise seeds each shrunk scenario is rerun under")->check(options::integer_in(0, 100000))->capture_default_str();
    cmd.add_option("--shrink-budget", o.shrink_budget, "missions per shrinking")->check(options::integer_in(0, 1000000))->capture_default_str();
}
} // namespace

Run add_falsify(CLI::App& app) {
    auto* cmd = app.add_subcommand("falsify", "search a space of worlds for missions that break a property; shrink, classify and keep them");
    auto o = std::make_shared<falsify::FalsifyOptions>();
    auto methods = std::make_shared<std::string>("corners,uniform,cem");
    auto replay = std::make_shared<std::string>();
    auto from_checker = std::make_shared<bool>(false);
    add_search_options(*cmd, *o, *methods);
    cmd->add_flag("--from-checker", *from_checker, "search for each check the chart fails, with the property that shows it");
    auto* out = cmd->add_option("--out", o->out, "the folder to write (scenarios, traces, pictures, results.csv, summary.txt)");
    auto* rep = cmd->add_option("--replay", *replay, "re-run every scenario in DIR (or one FILE) against its header's verdict")->check(CLI::ExistingPath);
    rep->excludes(out);
    auto merge = std::make_shared<std::vector<std::string>>();
    cmd->add_option("--merge", *merge, "print the summary of the shards' folders DIR... (of --shard I/N runs) as one run's")
        ->check(CLI::ExistingDirectory)
        ->excludes(out)
        ->excludes(rep);
    return [cmd, o, methods, replay, from_checker, merge]() -> int {
        if (!cmd->parsed()) return -1;
        if (!merge->empty()) return merge_shards(*merge);
        if (cmd->count("--jobs") == 0) o->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        if (!replay->empty()) {
            const auto r = falsify::replay_scenarios(*replay, o->jobs);
            std::cout << falsify::format_replay(r);
            for (const auto& x : r)
                if (!x.as_expected()) return 1;
            return 0;
        }
        if (o->out.empty() || o->space.empty() || (o->properties.empty() && !*from_checker))
            throw CLI::RequiredError("falsify needs --space, --property (or --from-checker) and --out, or --replay, or --merge");
        o->methods = read_methods(*methods);
        o->command = command_line(*o, *methods, *from_checker);
        const bool tty = isatty(STDERR_FILENO) != 0;
        const auto progress = tty ? std::function<void(const falsify::Progress&)>(draw_progress) : nullptr;
        if (*from_checker) {
            const auto leads = falsify::search_from_checker(*o, progress);
            if (tty) std::fprintf(stderr, "\n");
            std::cout << falsify::format_leads(leads);
            const bool found = std::any_of(leads.begin(), leads.end(), [](const falsify::Lead& l) { return !l.found.empty(); });
            return found ? 1 : 0;
        }
        const auto r = falsify::run_falsify(*o, progress);
        if (tty) std::fprintf(stderr, "\n");
        std::cout << falsify::format_summary(*o, r);
        return r.failures.empty() ? 0 : 1;
    };
}

} // namespace forager::cli
