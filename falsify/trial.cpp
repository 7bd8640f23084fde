#include "falsify/trial.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "falsify/parallel.hpp"

namespace forager::falsify {
namespace {
using clock = std::chrono::steady_clock;
double since(clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); }

std::uint64_t stream_of(const TrialSettings& ts) {
    return 1000003ULL * static_cast<std::uint64_t>(ts.trial) + static_cast<std::uint64_t>(ts.method);
}
} // namespace

std::string with_top_level(const std::string& text, const std::string& key, const std::string& value) {
    std::istringstream in(text);
    std::ostringstream out;
    bool done = false, in_table = false;
    for (std::string line; std::getline(in, line);) {
        const std::size_t start = line.find_first_not_of(" \t");
        if (start != std::string::npos && line[start] == '[') in_table = true;
        const bool is_key = !in_table && !done && start != std::string::npos && line.compare(start, key.size(), key) == 0 &&
                            line.find_first_not_of(" \t", start + key.size()) != std::string::npos &&
                            line[line.find_first_not_of(" \t", start + key.size())] == '=';
        if (is_key) {
            out << key << " = " << value << "\n";
            done = true;
        } else {
            out << line << "\n";
        }
    }
    return done ? out.str() : key + " = " + value + "\n" + out.str();
}

Candidate make_candidate(const sim::Space& space, const Point& u, std::uint64_t seed, double duration_s) {
    Candidate c;
    c.seed = seed;
    for (std::size_t i = 0; i < space.dims.size(); ++i) {
        const auto& d = space.dims[i];
        double v = d.lo + u[i] * (d.hi - d.lo);
        if (d.integer) v = std::round(v);
        c.values.push_back(v);
    }
    c.text = candidate_text(space, c.values, seed, duration_s);
    return c;
}

std::optional<std::string> try_candidate_text(const sim::Space& space, const std::vector<double>& values, std::uint64_t seed,
                                              double duration_s) {
    try {
        return candidate_text(space, values, seed, duration_s);
    } catch (const sim::ScenarioError&) {
        return std::nullopt;
    }
}

std::string candidate_text(const sim::Space& space, const std::vector<double>& values, std::uint64_t seed, double duration_s) {
    std::string text = sim::scenario_text(space, values, seed);
    if (duration_s <= 0) return text;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", duration_s);
    return with_top_level(text, "duration_s", buf);
}

namespace {
// The next batch from the trial's stream: each point's candidate, or an
// invalid outcome where the point is no world (counted, not run).
void propose(const sim::Space& space, const TrialSettings& ts, Proposer& proposer, std::vector<Point>& points,
             std::vector<Candidate>& batch, std::vector<Outcome>& outcomes, int room) {
    points = proposer.next(static_cast<std::size_t>(room));
    batch.assign(points.size(), {});
    outcomes.assign(points.size(), {});
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::uint64_t seed = proposer.noise_seed();
        try {
            batch[i] = make_candidate(space, points[i], seed, ts.duration_s);
        } catch (const sim::ScenarioError& e) {
            outcomes[i].valid = false;
            outcomes[i].error = e.what();
        }
    }
}

// Counts one outcome in proposal order; true once the trial is over (a violation, without --all).
bool count(const TrialSettings& ts, const RunSettings& rs, const Candidate& c, const Outcome& o, TrialResult& tr) {
    if (!o.valid) {
        ++tr.invalid;
        return false;
    }
    ++tr.simulations;
    tr.best_score = std::min(tr.best_score, o.score);
    for (std::size_t p = 0; p < rs.properties.size(); ++p) {
        const double m = property_margin(rs.properties[p], o.result, *rs.graph);
        if (m < 0 && (ts.all || !tr.falsified())) tr.found.push_back({c, tr.simulations, static_cast<int>(p), m});
    }
    return !ts.all && tr.falsified();
}
} // namespace

TrialResult run_trial(const sim::Space& space, const RunSettings& rs, const TrialSettings& ts,
                      const std::function<void(int)>& progress) {
    const auto t0 = clock::now();
    double missions_s = 0;
    TrialResult tr;
    tr.settings = ts;
    tr.best_score = std::numeric_limits<double>::infinity();
    Proposer proposer(ts.method, space.dims.size(), Rng::seeded(ts.seed, stream_of(ts)));
    std::vector<Point> points;
    std::vector<Candidate> batch;
    std::vector<Outcome> outcomes;
    bool over = false;
    while (tr.simulations < ts.budget && !over) {
        propose(space, ts, proposer, points, batch, outcomes, ts.budget - tr.simulations);
        // Run `jobs` at a time and count in proposal order: the first violation is
        // the same on any number of threads, and none runs past it for nothing.
        std::vector<double> scores(points.size(), std::numeric_limits<double>::infinity());
        const std::size_t chunk = static_cast<std::size_t>(std::max(1, ts.jobs));
        for (std::size_t from = 0; from < batch.size() && !over; from += chunk) {
            const std::size_t to = std::min(batch.size(), from + chunk);
            const auto m0 = clock::now();
            parallel_for(to - from, ts.jobs, [&](std::size_t k) {
                if (outcomes[from + k].valid) outcomes[from + k] = evaluate(batch[from + k].text, space.name, rs);
            });
            missions_s += since(m0);
            for (std::size_t i = from; i < to && !over; ++i) {
                over = count(ts, rs, batch[i], outcomes[i], tr);
                if (outcomes[i].valid) scores[i] = outcomes[i].score;
            }
        }
        proposer.tell(points, scores);
        if (progress) progress(tr.simulations);
        if (tr.invalid > 100 * ts.budget) throw std::runtime_error(space.name + ": almost no point of the space is a valid world");
    }
    tr.wall_s = since(t0);
    tr.search_s = tr.wall_s - missions_s;
    return tr;
}

} // namespace forager::falsify
