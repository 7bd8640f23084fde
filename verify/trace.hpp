#pragma once
// A counterexample as a replayable story, in the manner of SPIN's trails: the
// valuation fed on each tick, the row that fired and the state reached; a
// lasso's cycle repeats from cycle_start forever.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "verify/explore.hpp"

namespace forager::verify {

struct TraceStep {
    Predicates v;
    int row = -1;  // the row that fired, -1 if none
    int leaf = -1; // the active leaf after the step
};

struct Trace {
    std::vector<TraceStep> steps; // from the initial configuration
    int cycle_start = -1;         // steps[cycle_start..] repeat forever; -1: not a lasso
};

// The BFS path from the initial node to `node`.
Trace path_to(const Graph& g, int node);
void append(Trace& t, const Graph& g, const Edge& e);

// Numbered steps: "  3  Search/Wander  +obj  --[obj && N3]-->  Grasp".
std::string format(const Trace& t, const ChartGraph& g, int initial_leaf);

nlohmann::json to_json(const Trace& t, const ChartGraph& g, const std::string& check, const std::string& summary);
// Throws std::runtime_error naming what is wrong and where.
Trace trace_from_json(const nlohmann::json& j, const ChartGraph& g);

// Feeds the trace's valuations to a fresh copy of the chart; returns "" if
// every step fires the recorded row and reaches the recorded state, or what
// differed first.
std::string replay(const Trace& t, Chart& chart);

} // namespace forager::verify
