#pragma once
// Breadth-first exploration of a compiled chart under every admissible
// valuation: the chart is copied at each node and fed each valuation, so the
// graph is exactly what the Boost.MSM machine does.
#include <cstdint>
#include <memory>
#include <vector>

#include "spec/step.hpp"
#include "verify/model.hpp"

namespace forager::verify {

struct Edge {
    int from = -1;
    int to = -1;
    Predicates v;
    int row = -1; // the row that fired, -1 if none (the chart waits)
};

struct Node {
    int leaf = -1;
    Env env;
    int parent_edge = -1; // BFS tree: the edge that first reached this node
    int depth = 0;
    std::uint32_t first_edge = 0; // out-edges are edges[first_edge, end_edge)
    std::uint32_t end_edge = 0;
};

struct Graph {
    std::vector<Node> nodes;
    std::vector<Edge> edges;
    std::vector<std::unique_ptr<Chart>> charts; // the machine at each node
    std::size_t configurations = 0;             // distinct active configurations
    std::size_t transitions = 0;                // edges on which a row fired
};

Graph explore(const Chart& initial, const ChartFacts& facts);

// An explored edge as the tick it stands for (spec/step.hpp): what the
// invariants and the run-time monitors read.
inline spec::Step step_of(const ChartGraph& chart, const Graph& g, const Edge& e) {
    const Node& from = g.nodes[static_cast<std::size_t>(e.from)];
    const Node& to = g.nodes[static_cast<std::size_t>(e.to)];
    return {chart, from.leaf, to.leaf, e.v, e.row, to.env.holding};
}

// Every valuation (all 2^kPredCount), for the checks that look beyond admissible ones.
inline constexpr unsigned kValuations = 1u << kPredCount;

} // namespace forager::verify
