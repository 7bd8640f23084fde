#include "verify/explore.hpp"

#include <array>
#include <deque>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

namespace forager::verify {
namespace {
std::uint32_t key(int leaf, const Env& e) { return static_cast<std::uint32_t>(leaf) << 8 | e.bits(); }

// Admissible valuations per (phase, env bits), computed on first use and
// shared by every exploration in the process (forager mutate explores
// thousands of charts under the one environment).
class Admissible {
public:
    static const std::vector<Predicates>& get(Phase phase, const Env& e) {
        static Admissible cache;
        Slot& slot = cache.slots_[static_cast<std::size_t>(phase)][e.bits()];
        std::call_once(slot.filled, [&] {
            for (unsigned b = 0; b < kValuations; ++b) {
                const Predicates v{static_cast<std::uint16_t>(b)};
                if (admissible(e, phase, v)) slot.list.push_back(v);
            }
        });
        return slot.list;
    }

private:
    struct Slot {
        std::once_flag filled;
        std::vector<Predicates> list;
    };
    std::array<std::array<Slot, 64>, 16> slots_{};
};
} // namespace

Graph explore(const Chart& initial, const ChartFacts& facts) {
    Graph g;
    std::unordered_map<std::uint32_t, int> index;
    std::unordered_set<int> leaves;

    Node root;
    root.leaf = initial.active().leaf();
    g.nodes.push_back(root);
    g.charts.push_back(initial.clone());
    index.emplace(key(root.leaf, root.env), 0);

    auto scratch = initial.clone();
    for (std::size_t at = 0; at < g.nodes.size(); ++at) {
        const Node node = g.nodes[at]; // copy: nodes grows below
        leaves.insert(node.leaf);
        const Phase before = facts.phase(node.leaf);
        g.nodes[at].first_edge = static_cast<std::uint32_t>(g.edges.size());
        for (Predicates v : Admissible::get(before, node.env)) {
            scratch->copy_from(*g.charts[at]);
            const int row = scratch->step(v);
            const int leaf = scratch->active().leaf();
            const Env env = next_env(node.env, before, facts.phase(leaf), v, row >= 0);
            auto [it, added] = index.emplace(key(leaf, env), static_cast<int>(g.nodes.size()));
            if (added) {
                Node n;
                n.leaf = leaf;
                n.env = env;
                n.parent_edge = static_cast<int>(g.edges.size());
                n.depth = node.depth + 1;
                g.nodes.push_back(n);
                g.charts.push_back(scratch->clone());
            }
            g.edges.push_back({static_cast<int>(at), it->second, v, row});
            if (row >= 0) ++g.transitions;
        }
        g.nodes[at].end_edge = static_cast<std::uint32_t>(g.edges.size());
    }
    g.configurations = leaves.size();
    return g;
}

} // namespace forager::verify
