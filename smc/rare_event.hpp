#pragma once
// Rare events by importance sampling (forager smc --method ce-is): the
// cross-entropy method fits forager falsify's proposal model (falsify/
// proposer.hpp) over a space's unit box toward the event, level by level on
// the event's margin (Rubinstein and Kroese's multi-level CE, each level's
// elite weighted by its likelihood ratio), then estimates the event's chance
// under the nominal distribution (uniform over the space's worlds, as forager
// sweep --space draws them) from missions drawn from the fitted model.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "falsify/proposer.hpp"
#include "smc/outcome.hpp"
#include "stats/binomial.hpp"

namespace forager::smc {

// A mission at a point: its stage (0-based CE level; the estimate is stage
// `levels`), its index within the stage, the point and its noise seed. The
// same arguments, the same outcome; called from several threads at once.
struct PointMission {
    int stage = 0;
    std::size_t index = 0;
    falsify::Point u;
    std::uint64_t noise_seed = 0;
    double weight = 1; // the likelihood ratio: nominal density / the model's, at u
    bool estimate = false; // a mission of the estimate, not of a CE level
};
struct RareEventSettings {
    std::size_t dims = 0;          // the space's dimensions
    std::size_t population = 200;  // missions per CE level
    double rho = 0.1;              // the elite's share of a level
    std::size_t max_levels = 12;   // CE levels at most, before the estimate
    std::size_t samples = 1000;    // missions of the estimate
    double smoothing = 0.9;        // new model = smoothing * fit + (1 - smoothing) * old (falsify: 0.7, for a search)
    double min_sd = 0.02;          // every coordinate keeps at least this deviation (falsify: 0.05)
    double defensive = 0.1;        // the estimate's share of points from the nominal box (defensive importance sampling)
    double confidence = 0.95;      // of the interval
    std::uint64_t seed = 1;        // fixes every point and noise seed
    int jobs = 1;                  // missions in parallel
    int shard_index = 1, shard_count = 1; // run estimate missions I, I + N, ... only (every shard fits the same model)
    const std::atomic<bool>* stop = nullptr; // set (SIGINT): no new batch
    std::function<void(const PointMission&, const Outcome&)> used; // each mission run, in stage and index order (may be empty)
};

using PointFn = std::function<Outcome(const PointMission&)>;

struct Level {
    std::size_t missions = 0, valid = 0, events = 0; // run, that were worlds, in which the event happened
    double threshold = 0; // the rho-quantile of the margins, at least 0: the elite scored at or below it
};

struct RareEventResult {
    std::vector<Level> levels;      // the CE levels run
    bool reached = false;           // a level's threshold reached 0 (the model targets the event itself)
    std::size_t samples = 0, valid = 0, events = 0; // the estimate's missions, worlds, events
    double estimate = 0;            // mean(w * event) / the share of worlds: the nominal chance among worlds
    double std_error = 0;           // from the sample variances of both (independent) means
    stats::Interval interval;       // estimate +- z * std_error, within [0, 1]
    double ess = 0;                 // Kish's effective sample size of the events' weights: how many events the estimate rests on
    double variance_ratio = 0;      // plain Monte Carlo's variance at as many missions / the estimate's
    double mean_weight = 0;         // over the estimate's points: 1 expected (far from it, the model has lost the nominal mass)
    bool interrupted = false;
    bool partial = false;           // a shard: its share of the estimate only
    std::size_t missions() const;   // every mission run: levels and estimate
};

RareEventResult rare_event(const RareEventSettings& s, const PointFn& mission);

} // namespace forager::smc
