#include "verify/model.hpp"

#include "spec/step.hpp"

namespace forager::verify {

ChartFacts::ChartFacts(const ChartGraph& graph) : g(graph) {
    const std::size_t n = g.states.size();
    heads_home.assign(n, false);
    entry_leaf.assign(n, -1);
    for (std::size_t s = 1; s < n; ++s) {
        heads_home[s] = spec::heads_home(g, static_cast<int>(s));
        entry_leaf[s] = spec::entry_leaf(g, static_cast<int>(s));
    }
    rows_by_level.assign(n, {});
    for (std::size_t leaf = 1; leaf < n; ++leaf) {
        if (g.states[leaf].composite) continue;
        std::vector<int> chain; // root's child ... leaf
        for (int a = static_cast<int>(leaf); a > 0; a = g.states[static_cast<std::size_t>(a)].parent) chain.insert(chain.begin(), a);
        for (int active : chain) {
            std::vector<int> rows;
            for (std::size_t r = 0; r < g.rows.size(); ++r)
                if (g.rows[r].source == active) rows.push_back(static_cast<int>(r));
            rows_by_level[leaf].push_back(rows);
        }
    }
    progress.assign(g.rows.size(), false);
    for (std::size_t r = 0; r < g.rows.size(); ++r) progress[r] = spec::progress_row(g, static_cast<int>(r));
}

} // namespace forager::verify
