#pragma once
// What the statistics read of one mission: whether the query's path formula
// held and, for the rare-event search, how close the event came.
#include <atomic>
#include <cstdint>
#include <functional>

namespace forager::smc {

struct Outcome {
    bool valid = true;  // false: the point was no world (ce-is): not a mission, counted apart
    bool holds = false; // the query's path formula held (a mission of a Bernoulli trial)
    double score = 0;   // ce-is: the event's margin, < 0 exactly when the event happened
};

// Mission `seed` of a Monte Carlo sequence: the same seed, the same outcome.
// Called from several threads at once.
using MissionFn = std::function<Outcome(std::uint64_t seed)>;

// How a sequence of missions runs: seeds first, first + 1, ... in batches
// (smc/batches.hpp); outcomes are read in seed order, so where a sequential rule
// stops does not depend on the batches. `used` sees each outcome read, in
// order (forager smc writes its mission's line then).
struct SequenceSettings {
    std::uint64_t first = 1;          // the first mission's seed
    std::int64_t max_missions = 0;    // at most this many
    int jobs = 1;                     // missions in parallel
    const std::atomic<bool>* stop = nullptr; // set (SIGINT): no new batch
    std::function<void(std::uint64_t seed, const Outcome&)> used; // may be empty
};

} // namespace forager::smc
