#pragma once
// Monte Carlo over independent missions: Wald's sequential test of a bound,
// and estimates from a fixed number of missions (Okamoto's bound) or to a
// relative error (docs/smc.md).
#include <cstdint>

#include "smc/outcome.hpp"
#include "smc/query.hpp"
#include "stats/binomial.hpp"
#include "stats/sprt.hpp"

namespace forager::smc {

struct Counts {
    std::int64_t missions = 0; // outcomes read
    std::int64_t holds = 0;    // ... in which the path formula held
    bool interrupted = false;  // the stop flag ended the run early
};

// Wald's test of a query's bound THETA: H0 p <= THETA - delta against H1
// p >= THETA + delta (delta 0: min(THETA, 1 - THETA) / 2). `alpha` is the
// chance of a wrong "holds", `beta` of a wrong "does not hold": for '<=' a
// wrong "holds" is accepting H0 at p1 (Wald's beta), for '>=' accepting H1 at
// p0 (Wald's alpha). Throws std::invalid_argument when the region leaves [0, 1].
stats::SprtSettings test_settings(const Query& q, double alpha, double beta, double delta);
// Whether the query holds, given the test's decision (not Undecided).
bool query_holds(const Query& q, stats::Decision d);

struct TestResult {
    stats::Decision decision = stats::Decision::Undecided; // AcceptH1: the rate is at least p1
    Counts counts;
};
TestResult sequential_test(const stats::SprtSettings& test, const MissionFn& mission, const SequenceSettings& s);

struct EstimateSettings {
    double confidence = 0.95;
    double relative = 0;       // > 0: go on until the exact interval's half-width is at most this share of the estimate
    std::int64_t min_missions = 0; // read at least this many (a fixed sample: = max_missions)
};
Counts estimate(const EstimateSettings& e, const MissionFn& mission, const SequenceSettings& s);

// Shard `index` of `count` (1-based): its share of the first max_missions
// seeds, first + index - 1 + k * count, every one run. No rule reads them:
// the shards' lines, together, are what a run without --shard reads back.
Counts run_shard(const MissionFn& mission, const SequenceSettings& s, int index, int count);

} // namespace forager::smc
