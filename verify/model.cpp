#include "verify/model.hpp"

#include "spec/step.hpp"

namespace forager::verify {

ChartFacts::ChartFacts(const ChartGraph& graph) : g(graph) {
    const std::size_t n = g.states.size();
    heads_home.assign(n, false);
    entry_leaf.assign(n, -1);
    for (std::size_t s = 1; s < n; ++s) {
        heads_home[s] = spec::heads_home(g, static_cast<int>(s));
        int leaf = static_cast<int>(s);
        while (g.states[static_cast<std::size_t>(leaf)].composite)
            leaf = g.states[static_cast<std::size_t>(leaf)].initial_child;
        entry_leaf[s] = leaf;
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
    for (std::size_t r = 0; r < g.rows.size(); ++r) {
        const auto& row = g.rows[r];
        const bool delivers = g.states[static_cast<std::size_t>(entry_leaf[static_cast<std::size_t>(row.target)])].delivers;
        // Out of home to search: from the exit or after the rest, not from a
        // grasp or a return given up (a frozen cycle through those is a trap).
        const AdvancedBehavior from = advanced(row.source);
        const bool sets_out =
            advanced(row.target) == AdvancedBehavior::Search && (from == AdvancedBehavior::ExitHome || from == AdvancedBehavior::ReturnToHive);
        progress[r] = delivers || sets_out;
    }
}

} // namespace forager::verify
