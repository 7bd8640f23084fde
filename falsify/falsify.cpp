#include "falsify/falsify.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "falsify/artifacts.hpp"
#include "falsify/parallel.hpp"
#include "sim/sweep_report.hpp"
#include "statecharts/charts.hpp"

namespace forager::falsify {
namespace {
// Reruns of a scenario use seeds drawn from its own, never the same one.
std::uint64_t rerun_seed(std::uint64_t seed, int k) {
    return 1 + (seed * 1000003ULL + static_cast<std::uint64_t>(k)) % 999999999ULL;
}

// How often the shrunk scenario fails the same property under other noise seeds.
void measure_flakiness(const FalsifyOptions& opt, const RunSettings& rs, Reported& r) {
    std::vector<char> failed(static_cast<std::size_t>(opt.flaky_seeds), 0);
    parallel_for(failed.size(), opt.jobs, [&](std::size_t k) {
        const std::string seed = std::to_string(rerun_seed(r.found.candidate.seed, static_cast<int>(k) + 1));
        failed[k] = fails(evaluate(with_top_level(r.shrunk.text, "seed", seed), opt.space, rs), rs, r.found.property) ? 1 : 0;
    });
    r.flaky_runs = opt.flaky_seeds;
    r.flaky_failed = 0;
    for (char f : failed) r.flaky_failed += f;
}

// The window before the failure the checker's replay looks at: a stuck
// robot's whole story (its confinement, or its loop since the first turn-back),
// else the 5 s up to the moment it failed.
std::size_t window_ticks(const sim::Margin& m, double control_dt) {
    const double seconds = m.property == "no-stuck" ? m.t - m.since : 5.0;
    return static_cast<std::size_t>(seconds / control_dt);
}

// Replays the shrunk mission's predicates (`o`, kept) through the checker's model of the chart.
void classify(const verify::AbstractModel& model, const RunSettings& rs, const Outcome& o, Reported& r) {
    if (rs.properties[static_cast<std::size_t>(r.found.property)].row >= 0) {
        r.verdict.summary = "a coverage goal, not a failure";
        return;
    }
    const double dt = sim::MissionOptions{}.control_dt; // evaluate() runs every mission at the default tick
    const sim::Margin* m = o.result.margin(r.property);
    const auto tick = static_cast<std::size_t>(std::llround(m->t / dt));
    const std::size_t at = std::min(tick, o.result.predicates.empty() ? 0 : o.result.predicates.size() - 1);
    r.verdict = model.classify(o.result.predicates, at, window_ticks(*m, dt), r.property);
    if (r.verdict.cls != verify::FailureClass::ChartLogic || r.verdict.counterexample.steps.empty()) return;
    const ChartGraph& g = *rs.graph;
    r.counterexample = verify::format(r.verdict.counterexample, g, model.report().initial_leaf);
    r.counterexample_json = verify::to_json(r.verdict.counterexample, g, r.verdict.check, r.verdict.summary).dump(2) + "\n";
}

// Which trials of 1..trials this shard runs.
std::vector<int> shard_trials(const FalsifyOptions& opt) {
    if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count)
        throw std::invalid_argument("--shard: I/N needs 1 <= I <= N");
    std::vector<int> out;
    for (int t = opt.shard_index; t <= opt.trials; t += opt.shard_count) out.push_back(t);
    return out;
}

// The violations a trial reports: its first, or with --all the first of each property.
std::vector<const Found*> reported_of(const TrialResult& tr) {
    std::vector<const Found*> out;
    std::set<int> properties;
    for (const auto& f : tr.found)
        if (properties.insert(f.property).second) out.push_back(&f);
    return out;
}

std::string file_stem(int number, const std::string& property) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%03d-", number);
    std::string name = buf + property;
    for (auto& ch : name)
        if (ch == ':') ch = '-';
    return name;
}
} // namespace

std::string class_text(const Reported& r) {
    if (r.property.rfind("cover:", 0) == 0) return "coverage goal";
    return std::string(verify::class_name(r.verdict.cls)) + (r.verdict.check.empty() ? "" : " (" + r.verdict.check + ")");
}

std::string flakiness_text(const Reported& r) {
    if (r.flaky_runs == 0) return "not rerun under other seeds";
    const char* layout = r.shrunk.listed ? "" : "; its layout is drawn from each seed too";
    const auto [lo, hi] = sim::wilson95(r.flaky_failed, r.flaky_runs);
    char buf[192];
    std::snprintf(buf, sizeof buf, "fails under %d of %d other noise seeds (95%% CI %.0f-%.0f%%)%s", r.flaky_failed, r.flaky_runs,
                  100 * lo, 100 * hi, layout);
    return buf;
}

OutputFolder::OutputFolder(const std::string& path) : path_(path) {
    namespace fs = std::filesystem;
    if (fs::exists(path) && (!fs::is_directory(path) || !fs::is_empty(path)))
        throw std::invalid_argument("--out: '" + path + "' exists and is not an empty folder (falsify writes a folder of its own)");
    created_ = !fs::exists(path);
    fs::create_directories(path);
}

OutputFolder::~OutputFolder() {
    if (kept_) return;
    std::error_code ignored; // a run that failed leaves nothing behind
    if (created_) std::filesystem::remove_all(path_, ignored);
    else
        for (const auto& e : std::filesystem::directory_iterator(path_, ignored)) std::filesystem::remove_all(e.path(), ignored);
}

namespace {
// Shrinks, reruns, classifies and writes one violation a trial reports.
Reported report_violation(const sim::Space& space, const RunSettings& rs, const verify::AbstractModel& model,
                          const FalsifyOptions& opt, std::size_t method_index, int trial, const Found& f) {
    Reported r;
    r.number = static_cast<int>(method_index) * opt.trials + trial;
    r.method = opt.methods[method_index];
    r.trial = trial;
    r.found = f;
    r.property = rs.properties[static_cast<std::size_t>(f.property)].name;
    r.file = file_stem(r.number, r.property);
    r.shrunk = shrink(space, rs, r.found, opt.duration_s, opt.shrink_budget);
    r.margin = property_detail(rs.properties[static_cast<std::size_t>(f.property)], r.shrunk.outcome.result, *rs.graph);
    measure_flakiness(opt, rs, r);
    // The shrunk mission once more, with its trace, recording and predicates: for the class and the files.
    const sim::MissionOptions extra = failure_outputs(opt, r);
    const Outcome last = evaluate(r.shrunk.text, opt.space, rs, &extra);
    classify(model, rs, last, r);
    write_failure(opt, r, last);
    return r;
}
} // namespace

FalsifyResult run_falsify(const FalsifyOptions& opt, const std::function<void(const Progress&)>& progress) {
    // Everything that can be refused is read before the folder is made.
    const sim::Space space = sim::load_space(opt.space);
    const auto chart = make_chart(opt.chart, ExitMode::BackoffTurn);
    RunSettings rs{opt.chart, parse_properties(opt.properties, chart->graph()), &chart->graph()};
    const std::vector<int> trials = shard_trials(opt);
    const verify::AbstractModel model(*chart);
    OutputFolder folder(opt.out);

    FalsifyResult res;
    Progress p{0, trials.size() * opt.methods.size(), 0, opt.budget, "search"};
    for (std::size_t mi = 0; mi < opt.methods.size(); ++mi) {
        for (int t : trials) {
            TrialSettings ts{opt.methods[mi], t, opt.seed, opt.budget, opt.all, opt.jobs, opt.duration_s};
            auto on_batch = [&](int sims) {
                p.simulations = sims;
                p.stage = "search";
                if (progress) progress(p);
            };
            res.trials.push_back(run_trial(space, rs, ts, on_batch));
            for (const Found* f : reported_of(res.trials.back())) {
                p.stage = "shrink";
                if (progress) progress(p);
                res.failures.push_back(report_violation(space, rs, model, opt, mi, t, *f));
            }
            ++p.trials_done;
        }
    }
    write_results(opt, res);
    folder.keep();
    return res;
}

namespace {
// For each cover:ROW property: in which trials the row fired, or that it did not within the budget.
std::string coverage_lines(const FalsifyOptions& opt, std::size_t trials, const std::vector<SummaryLine>& failures) {
    const auto chart = make_chart(opt.chart, ExitMode::BackoffTurn);
    std::ostringstream o;
    for (const auto& p : parse_properties(opt.properties, chart->graph())) {
        if (p.row < 0) continue;
        const auto& row = chart->graph().rows[static_cast<std::size_t>(p.row)];
        o << p.name << " (" << chart->graph().states[static_cast<std::size_t>(row.source)].path << " --[" << row.guard << "]--> "
          << chart->graph().states[static_cast<std::size_t>(row.target)].path << "): ";
        int fired = 0;
        std::string first;
        for (const auto& f : failures)
            if (f.property == p.name && ++fired == 1) first = f.file + ".toml";
        if (fired > 0)
            o << "fired in " << fired << " of " << trials << " trials (first: " << first << ")\n";
        else
            o << "not reached within the budget (" << opt.budget << " simulations in each of " << trials << " trials)\n";
    }
    return o.str();
}
} // namespace

std::vector<SummaryLine> summary_lines(const FalsifyResult& r) {
    std::vector<SummaryLine> out;
    char buf[256];
    for (const auto& f : r.failures) {
        std::snprintf(buf, sizeof buf, "%s.toml  %s trial %d, simulation %d: margin %.3f, %s; %s; %s\n", f.file.c_str(),
                      method_name(f.method), f.trial, f.found.simulation, f.margin.value, class_text(f).c_str(),
                      flakiness_text(f).c_str(), f.shrunk.status());
        out.push_back({f.property, f.file, buf});
    }
    return out;
}

std::string format_summary(const FalsifyOptions& opt, const FalsifyResult& r) { return format_summary(opt, r.trials, summary_lines(r)); }

std::string format_summary(const FalsifyOptions& opt, const std::vector<TrialResult>& trials, const std::vector<SummaryLine>& failures) {
    std::ostringstream o;
    char buf[256];
    o << "forager falsify: chart " << opt.chart << ", space " << opt.space << ", property " << opt.properties << ", budget "
      << opt.budget << " simulations per trial, seed " << opt.seed << "\n";
    o << "method    falsified  rate   95% CI      mean sims to 1st  missions s  search %\n";
    for (Method m : opt.methods) {
        int n = 0, k = 0;
        double sims = 0, wall = 0, search = 0;
        for (const auto& t : trials) {
            if (t.settings.method != m) continue;
            ++n;
            wall += t.wall_s;
            search += t.search_s;
            if (t.falsified()) ++k, sims += t.found.front().simulation;
        }
        const auto [lo, hi] = sim::wilson95(k, n);
        char mean[32] = "-";
        if (k > 0) std::snprintf(mean, sizeof mean, "%.1f", sims / k);
        if (n == 0) {
            o << method_name(m) << ": no trial of 1.." << opt.trials << " falls to shard " << opt.shard_index << "/" << opt.shard_count
              << "\n";
            continue;
        }
        std::snprintf(buf, sizeof buf, "%-9s %4d/%-4d  %4.0f%%  %3.0f-%3.0f%%    %-16s  %10.1f  %7.2f\n", method_name(m), k, n,
                      100.0 * k / n, 100 * lo, 100 * hi, mean, wall - search, wall > 0 ? 100 * search / wall : 0.0);
        o << buf;
    }
    o << "(mean simulations over the falsified trials; search %: the share of the trials' wall time not spent in missions)\n";
    o << coverage_lines(opt, trials.size(), failures);
    for (const auto& f : failures) o << f.text;
    return o.str();
}

} // namespace forager::falsify
