#pragma once
// One falsification trial: a method proposes points of the space until a
// property is violated (or, with `all`, until the budget is spent). Every
// draw comes from the trial's own stream, fixed by (seed, method, trial), so a
// trial gives the same result alone, in a shard or beside others, on any
// number of threads.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "falsify/evaluate.hpp"
#include "falsify/proposer.hpp"
#include "sim/space.hpp"

namespace forager::falsify {

struct TrialSettings {
    Method method = Method::Cem;
    int trial = 1;              // 1-based: with the seed, it fixes the trial's stream
    std::uint64_t seed = 1;     // --seed
    int budget = 100;           // simulations at most
    bool all = false;           // go on after the first violation
    int jobs = 1;               // missions in parallel within a batch
    double duration_s = 0;      // > 0: every mission this long (--time)
};

// A violation found: the candidate, the simulation that found it (1-based), the property.
struct Found {
    Candidate candidate; // the world
    int simulation = 0;  // which simulation of the trial (1-based)
    int property = -1;   // index into RunSettings::properties
    double margin = 0;   // its margin there (< 0)
};

struct TrialResult {
    TrialSettings settings;  // how it ran
    int simulations = 0;     // run (to the first violation, or all of the budget)
    int invalid = 0;         // points that were no world (not counted as simulations)
    double best_score = 0;   // the least score seen
    std::vector<Found> found; // the first violation; with `all`, every one
    double wall_s = 0;       // the trial's wall time
    double search_s = 0;     // of wall_s: proposing and bookkeeping, not missions
    bool falsified() const { return !found.empty(); }
};

// The candidate at unit point `u`: coordinates scaled to each dimension's
// range (integers rounded), the scenario text with `seed` and, when
// duration_s > 0, that duration.
Candidate make_candidate(const sim::Space& space, const Point& u, std::uint64_t seed, double duration_s);

// The scenario text of `values` (one per dimension, in its units) with `seed`
// and, when duration_s > 0, that duration. Throws sim::ScenarioError when the
// point is no world.
std::string candidate_text(const sim::Space& space, const std::vector<double>& values, std::uint64_t seed, double duration_s);

// The same, or nothing when the point is no world (objects that do not fit, ...).
std::optional<std::string> try_candidate_text(const sim::Space& space, const std::vector<double>& values, std::uint64_t seed,
                                              double duration_s);

// The scenario text with top-level `key = value` set (replaced where the file
// has it before its first table, else added as the first line).
std::string with_top_level(const std::string& text, const std::string& key, const std::string& value);

// `progress(simulations done)` is called after each batch, from this thread.
TrialResult run_trial(const sim::Space& space, const RunSettings& rs, const TrialSettings& ts,
                      const std::function<void(int)>& progress = nullptr);

} // namespace forager::falsify
