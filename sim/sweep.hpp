#pragma once
// Sweeps: one mission per seed, in parallel threads (one Box2D world each,
// nothing shared), one JSON line per mission, resumable.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/mission.hpp"

namespace forager::sim {

struct SweepOptions {
    std::uint64_t first_seed = 1, last_seed = 1; // inclusive
    std::string chart = "fixed";
    std::string scenario;  // empty: the built-in mission
    std::string space;     // a search space (sim/space.hpp): each seed runs the world it draws from it (sim::scenario_at_seed)
    double duration_s = 0; // 0: the scenario's
    int jobs = 1;
    int shard_index = 1, shard_count = 1; // --shard I/N: seeds first + (I-1), first + (I-1) + N, ...
    Faults faults;
    std::optional<WanderMode> wander; // overrides the scenario's (the paper's two wandering strategies or forager's three)
    std::optional<ExitMode> exit_home; // likewise
    std::string out;                      // JSON lines, appended
    std::string trace_dir;                // non-empty: each mission's CSV trace as TRACE_DIR/SEED.csv (an existing folder)
};

struct SweepProgress {
    std::size_t done = 0, total = 0;
    double elapsed_s = 0;
};

// Reads the JSON lines of `path` (nothing if there is no such file) and calls
// visit(record, line number) for each. A line that is no mission record (an
// object with an unsigned seed and a chart) throws std::runtime_error naming
// path:line; a last line cut short (an interrupted write) is cut away from
// the file. forager sweep and forager smc resume through it.
void read_mission_lines(const std::string& path, const std::function<void(const nlohmann::json&, int)>& visit);

// The seeds already in `out` for this chart and scenario. A last line cut
// short (an interrupted write) is dropped from the file; any other line that
// is not a mission record throws std::runtime_error naming file:line.
std::set<std::uint64_t> seeds_done(const std::string& out, const std::string& chart, const std::string& scenario,
                                   const std::string& faults = "", const std::string& strategy = "");

// "wander=random-moves exit-home=edge-follow" ("" for the paper's final strategies;
// wander=ballistic, persistent or levy for forager's).
std::string strategy_label(const std::optional<WanderMode>& wander, const std::optional<ExitMode>& exit_home);

// Seed `seed`'s mission as its JSON line holds it: the mission's report
// (sim/report.hpp) with the scenario (or space), duration, fault and strategy
// labels that tell sweeps apart. forager smc's Monte Carlo missions are these.
nlohmann::json sweep_record(const SweepOptions& opt, std::uint64_t seed);

// Runs the missions not yet in `out`, appending their lines in seed order.
// Stops taking new seeds once `stop` is set (SIGINT); the file stays valid.
// Returns the number of missions run.
std::size_t run_sweep(const SweepOptions& opt, const std::atomic<bool>& stop,
                      const std::function<void(const SweepProgress&)>& progress);

} // namespace forager::sim
