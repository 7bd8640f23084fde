#pragma once
// A chart run from its ChartGraph alone: the rows, their guards and MSM's
// priority (ChartGraph::tried_rows, the deepest active state's rows first).
// `forager mutate` edits a compiled chart's graph and runs the result through
// the checker as this; a test proves it does what the Boost.MSM machine does
// on every reachable configuration and valuation of every shipped chart.
#include <memory>
#include <vector>

#include "core/chart.hpp"

namespace forager::verify {

class TableChart final : public Chart {
public:
    explicit TableChart(std::shared_ptr<const ChartGraph> g);
    const ChartGraph& graph() const override { return *table_->graph; }
    std::unique_ptr<Chart> clone() const override { return std::make_unique<TableChart>(*this); }
    void copy_from(const Chart& other) override { active_ = static_cast<const TableChart&>(other).active_; }
    void restart() override;
    int step(Predicates p) override;
    ActivePath active() const override { return active_; }
    // Puts the chart in configuration `a` (a path of this graph's states).
    void set_active(const ActivePath& a) { active_ = a; }

private:
    struct Table {
        std::shared_ptr<const ChartGraph> graph;
        std::vector<std::vector<int>> tried; // [state]: tried_rows, read once
    };
    std::shared_ptr<const Table> table_;
    ActivePath active_;
    void enter(int state); // `state` becomes active at its depth, then its initial children
};

} // namespace forager::verify
