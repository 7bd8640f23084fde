#pragma once
// forager smc's real missions. A Monte Carlo mission is forager sweep's
// mission of its seed (sim::sweep_record), so its line is a sweep line and a
// sweep's file resumes an smc run and the other way round. A rare-event
// mission is a point of the space as forager falsify runs it (a candidate
// scenario text), with an `smc` member naming its level, index, point and
// likelihood ratio. Lines already in the --out file are read back, not rerun:
// an interrupted run resumes, and shards' files, concatenated, decide.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "smc/query.hpp"
#include "smc/rare_event.hpp"
#include "sim/space.hpp"

namespace forager::smc {

struct MissionSettings {
    std::string chart = "fixed";
    std::string scenario; // a scenario file, or
    std::string space;    // a space file, or neither: the default arena
    Query query;          // its horizon is every mission's duration
    std::uint64_t ce_seed = 1; // ce-is: the run's --seed (part of a line's identity)
};

// The --out file: records read back by key, new ones appended in order.
class MissionLog {
public:
    // Reads `path` (if it exists) keeping the lines of these settings; a last
    // line cut short is cut away; a line that is no mission record throws
    // std::runtime_error "path:line: ...". An empty path: nothing kept or written.
    MissionLog(const std::string& path, const MissionSettings& s);

    const nlohmann::json* seed_record(std::uint64_t seed) const;
    // Throws std::runtime_error when the file's mission of this stage and index
    // lies at another point (the file is another run's).
    const nlohmann::json* point_record(const PointMission& m) const;
    std::size_t read_back() const { return seeds_.size() + points_.size(); } // records kept from the file

    void append(const nlohmann::json& record); // one line, flushed
    std::size_t written() const { return written_; }

private:
    std::string path_;
    std::map<std::uint64_t, nlohmann::json> seeds_;                      // Monte Carlo records by seed
    std::map<std::pair<int, std::size_t>, std::pair<nlohmann::json, int>> points_; // ce-is records by (stage, index), with their line
    std::size_t written_ = 0;
};

// The scenario label of the lines (what forager report groups them by).
std::string scenario_label(const MissionSettings& s);
std::string point_label(const MissionSettings& s, const PointMission& m); // "SPACE ce-is level 2", "SPACE ce-is estimate"

// The outcome a record gives the query.
Outcome outcome_of(const Query& q, const nlohmann::json& record);

// Missions by seed, read back from `log` or run. Fresh records wait in
// `fresh` until the sequence reads them (then forager smc appends them).
class FreshRecords {
public:
    void put(std::uint64_t key, nlohmann::json j);
    nlohmann::json take(std::uint64_t key); // null if it was read back, not run
private:
    std::mutex mu_;
    std::map<std::uint64_t, nlohmann::json> waiting_;
};

MissionFn monte_carlo_missions(const MissionSettings& s, const MissionLog& log, FreshRecords& fresh);
// Points of the space (unit coordinates): key stage * 2^32 + index in `fresh`.
PointFn point_missions(const MissionSettings& s, const sim::Space& space, const MissionLog& log, FreshRecords& fresh);
std::uint64_t point_key(const PointMission& m);

} // namespace forager::smc
