// forager smc: statistical model checking of missions (docs/smc.md). A query
// in UPPAAL SMC's form is tested by Wald's sequential test, estimated from a
// fixed or sequential number of missions, or (over a space, --method ce-is)
// estimated by cross-entropy importance sampling. The missions are written as
// sweep lines; the file resumes the run.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "options/numeric.hpp"
#include "sim/scenario.hpp"
#include "sim/space.hpp"
#include "smc/missions.hpp"
#include "smc/rare_event.hpp"
#include "smc/sequential.hpp"

namespace forager::cli {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_smc_sigint(int) { g_stop.store(true); }

struct SmcOptions {
    std::string query;
    std::string chart = "fixed", scenario, space, method = "mc", out, json;
    double alpha = 0.05, beta = 0.05, delta = 0;   // delta 0: min(theta, 1 - theta) / 2
    double epsilon = 0.05, confidence = 0.95, relative = 0;
    long long max_missions = 0;                    // 0: the method's own
    std::uint64_t seed = 1;
    int jobs = 0, shard_index = 1, shard_count = 1;
    smc::RareEventSettings ce;
};

std::string pct(double p) {
    char buf[32];
    std::snprintf(buf, sizeof buf, p < 0.001 && p > 0 ? "%.3g%%" : "%.2f%%", 100 * p);
    return buf;
}

// A count of the missions read, on a terminal only.
struct Progress {
    bool tty = isatty(STDERR_FILENO) != 0;
    std::int64_t missions = 0, events = 0;
    bool ended = false;
    void tick(bool event) {
        ++missions;
        if (event) ++events;
        if (tty && missions % 10 == 0) std::fprintf(stderr, "\rforager smc: %lld missions, the formula held in %lld ", static_cast<long long>(missions), static_cast<long long>(events));
    }
    void done() {
        if (tty && missions >= 10 && !ended) std::fprintf(stderr, "\n");
        ended = true;
    }
};

// The sequential test's line and JSON.
int decide(const SmcOptions& o, const smc::Query& q, const smc::MissionFn& missions, smc::SequenceSettings seq, nlohmann::json& j) {
    const stats::SprtSettings t = smc::test_settings(q, o.alpha, o.beta, o.delta);
    const stats::Sprt formulas(t);
    const stats::FixedSample fixed = stats::fixed_sample_size(t.p0, t.p1, t.alpha, t.beta);
    if (seq.max_missions <= 0) seq.max_missions = 10 * fixed.missions;
    const smc::TestResult r = smc::sequential_test(t, missions, seq);
    const bool above = r.decision == stats::Decision::AcceptH1;
    const bool holds = smc::query_holds(q, r.decision);
    const double worst = formulas.expected_missions(q.theta);
    std::ostringstream line;
    line << smc::format_query(q) << ": ";
    if (r.decision == stats::Decision::Undecided)
        line << (r.counts.interrupted ? "interrupted" : "undecided") << " after " << r.counts.missions << " missions";
    else
        line << (holds ? "holds" : "does not hold") << " (Wald's SPRT: p " << (above ? ">= " : "<= ") << (above ? t.p1 : t.p0) << ")"
             << " after " << r.counts.missions << " missions";
    line << ", the formula held in " << r.counts.holds << "\n"
         << "  indifference region [" << t.p0 << ", " << t.p1 << "], alpha " << o.alpha << ", beta " << o.beta << "\n"
         << "  expected missions (Wald): " << std::lround(formulas.expected_missions(t.p0)) << " at p = " << t.p0 << ", "
         << std::lround(formulas.expected_missions(t.p1)) << " at p = " << t.p1 << ", " << std::lround(worst) << " at p = " << q.theta
         << "; a fixed-sample test of the same errors needs " << fixed.missions << "\n";
    std::cout << line.str();
    j["method"] = "sprt";
    j["decision"] = r.decision == stats::Decision::Undecided ? nlohmann::json(nullptr) : nlohmann::json(holds);
    j["p0"] = t.p0;
    j["p1"] = t.p1;
    j["alpha"] = o.alpha;
    j["beta"] = o.beta;
    j["missions"] = r.counts.missions;
    j["true"] = r.counts.holds;
    j["expected_missions"] = {{"p0", formulas.expected_missions(t.p0)}, {"p1", formulas.expected_missions(t.p1)}, {"theta", worst}};
    j["fixed_sample_missions"] = fixed.missions;
    j["interrupted"] = r.counts.interrupted;
    if (r.decision == stats::Decision::Undecided) return r.counts.interrupted ? 130 : 3;
    return holds ? 0 : 1;
}

void interval_json(nlohmann::json& j, std::int64_t k, std::int64_t n, double confidence) {
    if (n == 0) return;
    const stats::Interval cp = stats::clopper_pearson(k, n, confidence);
    const stats::Interval w = stats::wilson(k, n, stats::two_sided_z(confidence));
    j["estimate"] = static_cast<double>(k) / static_cast<double>(n);
    j["clopper_pearson"] = {cp.lo, cp.hi};
    j["wilson"] = {w.lo, w.hi};
}

int estimate(const SmcOptions& o, const smc::Query& q, const smc::MissionFn& missions, smc::SequenceSettings seq, nlohmann::json& j) {
    smc::EstimateSettings e;
    e.confidence = o.confidence;
    e.relative = o.relative;
    const std::int64_t okamoto = stats::okamoto_missions(o.epsilon, o.confidence);
    if (o.relative <= 0) e.min_missions = seq.max_missions = seq.max_missions > 0 ? std::min<std::int64_t>(seq.max_missions, okamoto) : okamoto;
    else if (seq.max_missions <= 0) seq.max_missions = 1000000;
    const smc::Counts c = smc::estimate(e, missions, seq);
    std::ostringstream line;
    line << smc::format_query(q) << " = ";
    if (c.missions == 0) line << "? (no mission ran)\n";
    else {
        const stats::Interval cp = stats::clopper_pearson(c.holds, c.missions, o.confidence);
        const stats::Interval w = stats::wilson(c.holds, c.missions, stats::two_sided_z(o.confidence));
        line << pct(static_cast<double>(c.holds) / static_cast<double>(c.missions)) << " (" << c.holds << " of " << c.missions
             << " missions" << (c.interrupted ? ", interrupted" : "") << ")\n"
             << "  " << o.confidence * 100 << "% intervals: Clopper-Pearson " << pct(cp.lo) << " - " << pct(cp.hi) << ", Wilson "
             << pct(w.lo) << " - " << pct(w.hi) << "\n";
    }
    if (o.relative > 0) line << "  sequential: until the exact interval's half-width is at most " << o.relative * 100 << "% of the estimate\n";
    else line << "  Okamoto's bound: " << okamoto << " missions for |p_hat - p| <= " << o.epsilon << " with confidence " << o.confidence << "\n";
    std::cout << line.str();
    j["method"] = o.relative > 0 ? "sequential-estimate" : "okamoto";
    j["missions"] = c.missions;
    j["true"] = c.holds;
    j["okamoto_missions"] = okamoto;
    j["interrupted"] = c.interrupted;
    interval_json(j, c.holds, c.missions, o.confidence);
    return c.interrupted ? 130 : 0;
}

// An importance-sampled estimate is read only when at least 30 effective
// events carry it: below that its standard error is itself too noisy.
bool trustworthy(const smc::RareEventResult& r) { return r.ess >= 30; }

// The rare-event estimate's lines (and its relative errors into `j`).
std::string rare_text(const SmcOptions& o, const smc::Query& q, const smc::RareEventResult& r, nlohmann::json& j) {
    std::ostringstream line;
    line << smc::format_query(q) << " = ";
    if (r.interrupted) line << "? (interrupted after " << r.missions() << " missions: run the same command again to resume)\n";
    else if (r.events == 0) line << "? (no event among the estimate's " << r.valid << " missions: no importance-sampled estimate)\n";
    else
        line << pct(r.estimate) << (r.partial ? " (this shard's share only)" : "") << " by cross-entropy importance sampling, "
             << o.confidence * 100 << "% interval " << pct(r.interval.lo) << " - " << pct(r.interval.hi) << " (normal, delta method)\n";
    for (std::size_t k = 0; k < r.levels.size(); ++k)
        line << "  level " << k + 1 << ": " << r.levels[k].missions << " missions, " << r.levels[k].events << " events, threshold "
             << r.levels[k].threshold << "\n";
    if (!r.interrupted && !r.reached && !r.levels.empty())
        line << "  the levels did not reach the event (the last threshold is above 0): the model is fitted to near misses\n";
    if (!r.interrupted && r.events > 0 && !trustworthy(r))
        line << "  warning: the estimate rests on an effective " << r.ess << " events (fewer than 30): the interval is not to be trusted\n";
    if (!r.interrupted) {
        line << "  estimate: " << r.samples << " missions (" << r.valid << " worlds; a tenth from the nominal box), " << r.events
             << " events, effective sample size " << std::lround(r.ess) << ", mean weight " << r.mean_weight << " (1 expected)\n";
        if (r.events > 0) {
            const double rel = r.std_error / r.estimate;
            const double plain = (1 - r.estimate) / (r.estimate * rel * rel);
            if (trustworthy(r))
                line << "  variance ratio, plain Monte Carlo at " << r.valid << " missions over this estimate's: " << r.variance_ratio
                     << "; plain Monte Carlo needs " << std::lround(plain) << " missions for this relative error (" << rel * 100
                     << "%), ce-is used " << r.missions() << "\n";
            else
                line << "  no comparison with plain Monte Carlo: an estimate on so few effective events says nothing of its own error\n";
            j["relative_error"] = rel;
            j["relative_half_width"] = stats::two_sided_z(o.confidence) * rel; // what --relative asks of plain Monte Carlo
            j["plain_missions_for_same_error"] = plain;
        }
    }
    return line.str();
}

void rare_json(const smc::RareEventResult& r, nlohmann::json& j) {
    j["method"] = "ce-is";
    j["levels"] = nlohmann::json::array();
    for (const auto& l : r.levels) j["levels"].push_back({{"missions", l.missions}, {"worlds", l.valid}, {"events", l.events}, {"threshold", l.threshold}});
    j["reached"] = r.reached;
    j["missions"] = r.missions();
    j["samples"] = r.samples;
    j["worlds"] = r.valid;
    j["events"] = r.events;
    j["estimate"] = r.estimate;
    j["std_error"] = r.std_error;
    j["interval"] = {r.interval.lo, r.interval.hi};
    j["ess"] = r.ess;
    j["variance_ratio"] = r.variance_ratio;
    j["trustworthy"] = trustworthy(r);
    j["mean_weight"] = r.mean_weight;
    j["partial"] = r.partial;
    j["interrupted"] = r.interrupted;
}

int rare(const SmcOptions& o, const smc::Query& q, const smc::MissionSettings& ms, smc::MissionLog& log, smc::FreshRecords& fresh,
         Progress& progress, nlohmann::json& j) {
    const sim::Space space = sim::load_space(o.space);
    if (space.dims.empty()) throw std::invalid_argument("--method ce-is: the space '" + o.space + "' has no range to sample");
    smc::RareEventSettings s = o.ce;
    s.dims = space.dims.size();
    s.confidence = o.confidence;
    s.seed = o.seed;
    s.jobs = o.jobs;
    s.shard_index = o.shard_index;
    s.shard_count = o.shard_count;
    s.stop = &g_stop;
    s.used = [&](const smc::PointMission& m, const smc::Outcome& out) {
        const nlohmann::json rec = fresh.take(smc::point_key(m));
        if (!rec.is_null()) log.append(rec);
        if (out.valid) progress.tick(out.holds);
    };
    const smc::RareEventResult r = smc::rare_event(s, smc::point_missions(ms, space, log, fresh));
    progress.done();
    std::cout << rare_text(o, q, r, j);
    rare_json(r, j);
    return r.interrupted ? 130 : 0;
}

// Options that do not go together with the query or the method: refused before any mission.
void check_combination(const SmcOptions& o, const CLI::App& cmd, const smc::Query& q) {
    const bool ce = o.method == "ce-is";
    if (ce && (o.space.empty() || q.hypothesis() || q.always || q.property.empty()))
        throw std::invalid_argument("--method ce-is: needs --space and an estimate of '<> EVENT' whose event has a monitor margin (escaped, lost, stuck, undelivered, released-away, battery-away)");
    if (!ce && (cmd.count("--population") || cmd.count("--levels") || cmd.count("--samples")))
        throw std::invalid_argument("--population, --levels and --samples are options of --method ce-is");
    if (q.hypothesis() && (cmd.count("--epsilon") || cmd.count("--relative")))
        throw std::invalid_argument("--epsilon and --relative are for estimates; a query with a bound is decided by --alpha, --beta and --delta");
    if (!q.hypothesis() && (cmd.count("--alpha") || cmd.count("--beta") || cmd.count("--delta")))
        throw std::invalid_argument("--alpha, --beta and --delta are for a query with a bound ('<= THETA' or '>= THETA')");
    if (ce && (cmd.count("--epsilon") || cmd.count("--relative")))
        throw std::invalid_argument("--epsilon and --relative are for mc estimates; ce-is's precision follows --population, --levels and --samples");
    if (ce && cmd.count("--max-missions")) throw std::invalid_argument("--max-missions is for mc; ce-is runs --levels x --population, then --samples");
    if (!ce && o.shard_count > 1 && o.max_missions <= 0) throw std::invalid_argument("--shard: give --max-missions M, the missions the shards share");
}

// Monte Carlo over seeds: a shard's share, a test or an estimate.
int monte_carlo(const SmcOptions& o, const smc::Query& q, const smc::MissionSettings& ms, smc::MissionLog& log, smc::FreshRecords& fresh,
                Progress& progress, nlohmann::json& j) {
    smc::SequenceSettings seq;
    seq.first = o.seed;
    seq.max_missions = o.max_missions;
    seq.jobs = o.jobs;
    seq.stop = &g_stop;
    seq.used = [&](std::uint64_t seed, const smc::Outcome& out) {
        const nlohmann::json rec = fresh.take(seed);
        if (!rec.is_null()) log.append(rec);
        progress.tick(out.holds);
    };
    const smc::MissionFn missions = smc::monte_carlo_missions(ms, log, fresh);
    if (o.shard_count == 1) return q.hypothesis() ? decide(o, q, missions, seq, j) : estimate(o, q, missions, seq, j);
    // A shard runs its share of the first M missions; the merged files decide.
    const smc::Counts c = smc::run_shard(missions, seq, o.shard_index, o.shard_count);
    progress.done();
    std::cout << "forager smc: shard " << o.shard_index << "/" << o.shard_count << ": " << c.missions << " of the first " << o.max_missions
              << " missions" << (c.interrupted ? " (interrupted)" : "") << "; concatenate the shards' --out files and run without --shard to decide\n";
    j["method"] = "shard";
    j["missions"] = c.missions;
    j["interrupted"] = c.interrupted;
    return c.interrupted ? 130 : 0;
}

int run(const SmcOptions& o, const CLI::App& cmd, const CLI::Option& chart_option) {
    const smc::Query q = smc::parse_query(o.query);
    smc::MissionSettings ms;
    ms.chart = o.chart;
    ms.scenario = o.scenario;
    ms.space = o.space;
    ms.query = q;
    ms.ce_seed = o.seed;
    if (!o.scenario.empty()) ms.chart = chart_for(chart_option, o.chart, sim::load_scenario(o.scenario).chart, o.scenario);
    if (!o.space.empty()) sim::load_space(o.space); // a bad file is named before any mission
    check_combination(o, cmd, q);

    smc::MissionLog log(o.out, ms);
    smc::FreshRecords fresh;
    Progress progress;
    nlohmann::json j = {{"query", smc::format_query(q)}, {"chart", ms.chart}, {"scenario", smc::scenario_label(ms)},
                        {"horizon_s", q.horizon_s}, {"confidence", o.confidence}, {"seed", o.seed}, {"read_back", log.read_back()}};
    g_stop.store(false);
    auto* previous = std::signal(SIGINT, on_smc_sigint);
    int rc = 0;
    try {
        rc = o.method == "ce-is" ? rare(o, q, ms, log, fresh, progress, j) : monte_carlo(o, q, ms, log, fresh, progress, j);
    } catch (...) {
        std::signal(SIGINT, previous);
        throw;
    }
    std::signal(SIGINT, previous);
    progress.done();
    j["written"] = log.written();
    if (!o.out.empty())
        std::cerr << "forager smc: " << log.written() << " missions written to " << o.out
                  << (log.read_back() ? ", " + std::to_string(log.read_back()) + " read back" : "") << "\n";
    if (!o.json.empty()) write_file_atomic(o.json, j.dump(2) + "\n");
    return rc;
}
} // namespace

Run add_smc(CLI::App& app) {
    auto* cmd = app.add_subcommand("smc", "statistical model checking: test or estimate a mission query's probability with stated confidence (docs/smc.md)");
    auto o = std::make_shared<SmcOptions>();
    cmd->add_option("query", o->query, "'Pr[<=T](<> EVENT)', '... <= THETA' or '... >= THETA'; EVENT: escaped, stuck, lost, all_home, home>=K, ...; or '[] PROPERTY'")->required();
    auto* chart = add_chart_option(*cmd, o->chart);
    auto* scenario = cmd->add_option("--scenario", o->scenario, "a TOML scenario file: every mission runs it with its own seed")->check(CLI::ExistingFile);
    cmd->add_option("--space", o->space, "a search space: every mission runs the world its seed draws (ce-is: the space sampled)")->check(CLI::ExistingFile)->excludes(scenario);
    cmd->add_option("--method", o->method, "mc (Monte Carlo over seeds) or ce-is (cross-entropy importance sampling over --space)")
        ->check(CLI::IsMember({"mc", "ce-is"}));
    cmd->add_option("--alpha", o->alpha, "test: the chance of deciding 'holds' when p is at the far edge of the indifference region")->check(options::number_in({0.0, 0.49, true}));
    cmd->add_option("--beta", o->beta, "test: the chance of deciding 'does not hold' when p is at the near edge")->check(options::number_in({0.0, 0.49, true}));
    cmd->add_option("--delta", o->delta, "test: the indifference region's half-width around THETA (default: min(THETA, 1 - THETA) / 2)")->check(options::number_in({0.0, 0.5, true}));
    cmd->add_option("--epsilon", o->epsilon, "estimate: the absolute error Okamoto's bound sizes the sample for (default 0.05)")->check(options::number_in({0.0, 0.5, true}));
    cmd->add_option("--confidence", o->confidence, "estimate: the intervals' and the bound's confidence (default 0.95)")->check(options::number_in({0.0, 0.999999, true}));
    cmd->add_option("--relative", o->relative, "estimate: go on until the exact interval's half-width is at most R times the estimate")->check(options::number_in({0.0, 1.0, true}));
    cmd->add_option("--max-missions", o->max_missions, "at most M missions (test: default 10 x the fixed-sample size; with --shard: the missions shared)")->check(options::integer_in(1, 100000000));
    cmd->add_option("--population", o->ce.population, "ce-is: missions per cross-entropy level (default 200)")->check(options::integer_in(10, 1000000));
    cmd->add_option("--levels", o->ce.max_levels, "ce-is: cross-entropy levels at most (default 12)")->check(options::integer_in(1, 100));
    cmd->add_option("--samples", o->ce.samples, "ce-is: missions of the importance-sampled estimate (default 1000)")->check(options::integer_in(1, 100000000));
    cmd->add_option("--seed", o->seed, "mc: the first mission's seed; ce-is: the sampler's seed (default 1)")->check(options::seed());
    cmd->add_option("--jobs", o->jobs, "parallel missions (default: the machine's cores)")->check(options::integer_in(1, 1024));
    add_shard_option(*cmd, o->shard_index, o->shard_count,
                     "I/N: run this shard's share of the missions only; concatenate the shards' --out files and run again to decide");
    cmd->add_option("--out", o->out, "JSON-lines file of the missions (sweep lines): read back on a rerun, new ones appended");
    cmd->add_option("--json", o->json, "also write the result as JSON to FILE");
    return [cmd, o, chart]() -> int {
        if (!cmd->parsed()) return -1;
        if (o->jobs == 0) o->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        return run(*o, *cmd, *chart);
    };
}

} // namespace forager::cli
