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

// Seeds stay below 10^9: short to read in a file header and to type.
std::uint64_t draw_seed(Rng& r) { return 1 + r.next() % 999999999ULL; }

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

TrialResult run_trial(const sim::Space& space, const RunSettings& rs, const TrialSettings& ts,
                      const std::function<void(int)>& progress) {
    const auto t0 = clock::now();
    double missions_s = 0;
    TrialResult tr;
    tr.settings = ts;
    tr.best_score = std::numeric_limits<double>::infinity();
    Proposer proposer(ts.method, space.dims.size(), Rng::seeded(ts.seed, stream_of(ts)));
    while (tr.simulations < ts.budget && (ts.all || !tr.falsified())) {
        // Propose a batch and its seeds, in order, from the trial's stream.
        const auto points = proposer.next(static_cast<std::size_t>(ts.budget - tr.simulations));
        std::vector<Candidate> batch;
        std::vector<Outcome> outcomes(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::uint64_t seed = draw_seed(proposer.rng());
            try {
                batch.push_back(make_candidate(space, points[i], seed, ts.duration_s));
            } catch (const sim::ScenarioError& e) { // no world at this point: counted, not run
                batch.push_back({});
                outcomes[i].valid = false;
                outcomes[i].error = e.what();
            }
        }
        // Run it in parallel.
        const auto m0 = clock::now();
        parallel_for(batch.size(), ts.jobs, [&](std::size_t i) {
            if (outcomes[i].valid) outcomes[i] = evaluate(batch[i].text, space.name, rs);
        });
        missions_s += since(m0);
        // Count in proposal order, so the first violation is the same on any number of threads.
        std::vector<double> scores;
        for (std::size_t i = 0; i < batch.size() && (ts.all || !tr.falsified()); ++i) {
            if (!outcomes[i].valid) {
                ++tr.invalid;
                scores.push_back(std::numeric_limits<double>::infinity());
                continue;
            }
            ++tr.simulations;
            scores.push_back(outcomes[i].score);
            tr.best_score = std::min(tr.best_score, outcomes[i].score);
            if (outcomes[i].violated >= 0) tr.found.push_back({batch[i], tr.simulations, outcomes[i].violated, outcomes[i].score});
        }
        scores.resize(points.size(), std::numeric_limits<double>::infinity());
        proposer.tell(points, scores);
        if (progress) progress(tr.simulations);
        if (tr.invalid > 100 * ts.budget) throw std::runtime_error(space.name + ": almost no point of the space is a valid world");
    }
    tr.wall_s = since(t0);
    tr.search_s = tr.wall_s - missions_s;
    return tr;
}

} // namespace forager::falsify
