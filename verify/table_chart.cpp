#include "verify/table_chart.hpp"

namespace forager::verify {

TableChart::TableChart(std::shared_ptr<const ChartGraph> g) {
    auto t = std::make_shared<Table>();
    t->graph = std::move(g);
    t->tried.resize(t->graph->states.size());
    for (std::size_t s = 1; s < t->graph->states.size(); ++s) t->tried[s] = t->graph->tried_rows(static_cast<int>(s));
    table_ = std::move(t);
    restart();
}

void TableChart::enter(int state) {
    const ChartGraph& g = *table_->graph;
    for (int s = state;; s = g.states[static_cast<std::size_t>(s)].initial_child) {
        const StateInfo& info = g.states[static_cast<std::size_t>(s)];
        active_.depth = info.depth;
        active_.state[static_cast<std::size_t>(info.depth - 1)] = static_cast<std::int16_t>(s);
        if (!info.composite) return;
    }
}

void TableChart::restart() {
    active_ = ActivePath{};
    enter(table_->graph->states[0].initial_child);
}

int TableChart::step(Predicates p) {
    const ChartGraph& g = *table_->graph;
    for (int d = active_.depth; d-- > 0;)
        for (int r : table_->tried[static_cast<std::size_t>(active_.state[static_cast<std::size_t>(d)])])
            if (g.rows[static_cast<std::size_t>(r)].eval(p)) {
                enter(g.rows[static_cast<std::size_t>(r)].target); // leaving and re-entering resets: MSM keeps no history
                return r;
            }
    return -1;
}

} // namespace forager::verify
