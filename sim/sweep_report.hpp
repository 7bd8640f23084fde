#pragma once
// `forager report`: sweep results summarised per chart and scenario, beside
// the paper's Table 2.
#include <map>
#include <string>
#include <vector>

#include "sim/sweep_merge.hpp"

namespace forager::sim {

// One run-time monitor over a group's missions (docs/assurance.md).
struct MonitorTally {
    std::string kind;          // "assumption", "invariant", "requirement"
    int broken = 0;            // missions in which it fired
    int broken_complete = 0;   // ... that were complete all the same
};

struct SweepGroup {
    std::string chart, scenario, faults, strategy;
    int missions = 0;
    int complete = 0; // every object delivered, no escape, stuck or battery stop
    long delivered = 0, objects = 0;
    std::map<std::string, int> missions_with; // failure kind -> missions that had it
    std::map<std::string, long> failures_of;  // failure kind -> how many there were (lost: objects, re-collected: grasps)
    std::vector<double> collection_s;         // every delivered object's time
    int missions_with_rows = 0;               // missions whose line has per-row counts ("rows")
    std::vector<int> missions_fired;          // per chart row (ChartGraph::rows index): missions in which it fired
    // Run-time monitors, over the missions whose line has "broken" (forager
    // sweep since the monitors came): how many, how many complete, how many
    // with every assumption held throughout (and complete), each monitor that fired.
    int monitored = 0, monitored_complete = 0, all_held = 0, all_held_complete = 0;
    std::map<std::string, MonitorTally> monitors;
};

struct Stats {
    std::size_t n = 0;
    double mean = 0, median = 0, p90 = 0, ci95 = 0; // ci95: half-width of the mean's 95% interval
};
Stats stats_of(std::vector<double> v);
// Wilson's 95% interval for k successes in n trials.
std::pair<double, double> wilson95(int k, int n);

// Reads JSON-lines files written by `forager sweep`; throws std::runtime_error
// naming file:line for a line that is not a mission record. A seed its group
// has counted already (in any file) is not counted again; `merge`, when
// given, keeps where each seed and shard was read (merge_problems).
std::vector<SweepGroup> read_sweeps(const std::vector<std::string>& files, SweepMerge* merge = nullptr);

std::string format_sweeps(const std::vector<SweepGroup>& groups);
// Physical row coverage, per group: each row of the group's chart (its source
// -> target states and guard) with the missions in which it fired, then the
// rows no mission fired ("every row fired" when none).
std::string format_row_coverage(const SweepGroup& g);
std::string format_sweeps_markdown(const std::vector<SweepGroup>& groups);
// Issue 15's goal table, one Markdown row per group: objects home, all home,
// time per object, escaped, stuck, objects over the line, re-collections,
// every rate with Wilson's 95% interval (objects of one mission are not
// independent: their interval is narrower than it should be).
std::string format_goal_table(const std::vector<SweepGroup>& groups);
// Per group, the run-time monitors (docs/assurance.md): for each assumption
// the checker relies on, the share of missions in which it held throughout
// and how many of those were complete, beside how many were complete when it
// broke; every assumption together; then the chart's own invariants and
// requirements that a mission broke. Every rate with Wilson's 95% interval.
std::string format_assurance(const std::vector<SweepGroup>& groups);
// The same as one Markdown table.
std::string format_assurance_markdown(const std::vector<SweepGroup>& groups);
// Per group: a box plot of per-object times (whiskers at p10/p90) beside the
// paper's nine, and bars of the share of missions with each failure.
std::string format_sweeps_svg(const std::vector<SweepGroup>& groups);

} // namespace forager::sim
