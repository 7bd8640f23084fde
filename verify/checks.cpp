#include "verify/checks.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <set>

#include "spec/invariants.hpp"

namespace forager::verify {
namespace {

using EdgeFilter = std::function<bool(const Edge&)>;

struct Ctx {
    const ChartFacts& f;
    const Graph& g;
    const Node& node(int n) const { return g.nodes[static_cast<std::size_t>(n)]; }
    Phase phase_at(int n) const { return f.phase(node(n).leaf); }
    Trace path(int n) const { return path_to(g, n); }
};

std::string state_list(const Ctx& c, const std::set<int>& leaves) {
    std::string s;
    for (int l : leaves) s += (s.empty() ? "" : ", ") + c.f.path(l);
    return s;
}

std::string named(const Ctx& c, int row) {
    const auto& r = c.f.g.rows[static_cast<std::size_t>(row)];
    return "'" + r.guard + "'" + (r.negotiator.empty() ? "" : " (" + r.negotiator + ")");
}

// --- unreachable states and rows that never fire ---
CheckResult unreachable(const Ctx& c) {
    CheckResult r{"unreachable", "every state is reachable and every row can fire", {}};
    std::vector<bool> seen(c.f.g.states.size(), false), fired(c.f.g.rows.size(), false);
    for (const auto& n : c.g.nodes)
        for (int s = n.leaf; s > 0; s = c.f.g.states[static_cast<std::size_t>(s)].parent) seen[static_cast<std::size_t>(s)] = true;
    for (const auto& e : c.g.edges)
        if (e.row >= 0) fired[static_cast<std::size_t>(e.row)] = true;
    for (std::size_t s = 1; s < seen.size(); ++s)
        if (!seen[s]) r.findings.push_back({"state " + c.f.path(static_cast<int>(s)) + " is never active", {}});
    for (std::size_t i = 0; i < fired.size(); ++i)
        if (!fired[i]) {
            const auto& row = c.f.g.rows[i];
            r.findings.push_back({"row " + c.f.path(row.source) + " -> " + c.f.path(row.target) + " " +
                                      named(c, static_cast<int>(i)) + " never fires",
                                  {}});
        }
    return r;
}

// --- two rows of one table enabled at once ---
CheckResult conflict(const Ctx& c) {
    CheckResult r{"conflict", "no two rows of one table are ever enabled together (MSM would pick one silently)", {}};
    std::set<std::pair<int, int>> reported;
    for (std::size_t n = 0; n < c.g.nodes.size(); ++n) {
        const Node& node = c.g.nodes[n];
        for (std::uint32_t ei = node.first_edge; ei < node.end_edge; ++ei) {
            const Edge& e = c.g.edges[ei];
            for (const auto& level : c.f.rows_by_level[static_cast<std::size_t>(node.leaf)]) {
                std::vector<int> on;
                for (int row : level)
                    if (c.f.g.rows[static_cast<std::size_t>(row)].eval(e.v)) on.push_back(row);
                if (on.size() < 2) continue;
                const std::pair<int, int> key{on[0], on[1]};
                if (!reported.insert(key).second) continue;
                Finding f;
                f.summary = "in " + c.f.path(node.leaf) + " under {" + to_string(e.v) + "}: " + named(c, on[0]) +
                            " and " + named(c, on[1]) + " are both enabled; MSM fires " +
                            (e.row >= 0 ? named(c, e.row) : std::string("neither"));
                f.trace = c.path(static_cast<int>(n));
                append(f.trace, c.g, e);
                r.findings.push_back(f);
            }
        }
    }
    return r;
}

// --- stuck for good, wheels still, not at the designated end ---
CheckResult deadlock(const Ctx& c) {
    CheckResult r{"deadlock",
                  "no reachable state where, under inputs that can persist, no row ever fires and the wheels stand "
                  "still (except stopped at home on low battery)",
                  {}};
    std::set<int> reported;
    auto scratch = c.g.charts[0]->clone();
    for (std::size_t n = 0; n < c.g.nodes.size(); ++n) {
        const Node& node = c.g.nodes[n];
        const Phase ph = c.f.phase(node.leaf);
        if (wheels_turn(ph) || ph == Phase::Stopped || reported.count(node.leaf)) continue;
        Env settled = node.env; // after enough time: the timers elapsed, work over
        settled.fresh = false;
        settled.work_reset = false;
        settled.elapsed = false;
        const auto timer = timer_of(ph);
        for (unsigned b = 0; b < kValuations; ++b) {
            const Predicates v{static_cast<std::uint16_t>(b)};
            if (!v[Pred::work_over] || (timer && !v[*timer]) || !admissible(settled, ph, v)) continue;
            scratch->copy_from(*c.g.charts[n]);
            if (scratch->step(v) >= 0) continue;
            reported.insert(node.leaf);
            Finding f;
            f.summary = c.f.path(node.leaf) + " waits forever under {" + to_string(v) + "}: no row is enabled";
            f.trace = c.path(static_cast<int>(n));
            f.trace.cycle_start = static_cast<int>(f.trace.steps.size());
            f.trace.steps.push_back({v, -1, node.leaf});
            r.findings.push_back(f);
            break;
        }
    }
    return r;
}

// A subgraph: the out-edges of node v are edges[begin[v], end[v]) (edge
// indices into the graph, in the graph's order).
struct Subgraph {
    std::vector<std::uint32_t> begin, end, edges;
};

// The subgraph of the edges in `kept` (ascending edge indices).
Subgraph subgraph(const Graph& g, std::vector<std::uint32_t> kept) {
    Subgraph s{std::vector<std::uint32_t>(g.nodes.size(), 0), std::vector<std::uint32_t>(g.nodes.size(), 0), std::move(kept)};
    for (std::uint32_t i = 0; i < s.edges.size();) {
        const auto v = static_cast<std::size_t>(g.edges[s.edges[i]].from);
        s.begin[v] = i;
        while (i < s.edges.size() && static_cast<std::size_t>(g.edges[s.edges[i]].from) == v) ++i;
        s.end[v] = i;
    }
    return s;
}

Subgraph subgraph(const Graph& g, const EdgeFilter& keep) {
    std::vector<std::uint32_t> kept;
    for (std::uint32_t ei = 0; ei < g.edges.size(); ++ei)
        if (keep(g.edges[ei])) kept.push_back(ei);
    return subgraph(g, std::move(kept));
}

// Strongly connected components of the nodes over the subgraph's edges
// (Tarjan's, iterative). Returns the component of each node.
std::vector<int> components(const Graph& g, const Subgraph& sub, std::vector<std::vector<int>>& out) {
    const int n = static_cast<int>(g.nodes.size());
    std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0),
        comp(static_cast<std::size_t>(n), -1);
    std::vector<bool> on_stack(static_cast<std::size_t>(n), false);
    std::vector<int> stack;
    int counter = 0;
    struct Frame { int v; std::uint32_t next; };
    for (int root = 0; root < n; ++root) {
        if (index[static_cast<std::size_t>(root)] >= 0) continue;
        std::vector<Frame> frames{{root, sub.begin[static_cast<std::size_t>(root)]}};
        index[static_cast<std::size_t>(root)] = low[static_cast<std::size_t>(root)] = counter++;
        stack.push_back(root);
        on_stack[static_cast<std::size_t>(root)] = true;
        while (!frames.empty()) {
            Frame& fr = frames.back();
            const auto vi = static_cast<std::size_t>(fr.v);
            if (fr.next < sub.end[vi]) {
                const Edge& e = g.edges[sub.edges[fr.next++]];
                const auto w = static_cast<std::size_t>(e.to);
                if (index[w] < 0) {
                    index[w] = low[w] = counter++;
                    stack.push_back(e.to);
                    on_stack[w] = true;
                    frames.push_back({e.to, sub.begin[w]});
                } else if (on_stack[w]) {
                    low[vi] = std::min(low[vi], index[w]);
                }
                continue;
            }
            if (low[vi] == index[vi]) {
                std::vector<int> members;
                int w;
                do {
                    w = stack.back();
                    stack.pop_back();
                    on_stack[static_cast<std::size_t>(w)] = false;
                    comp[static_cast<std::size_t>(w)] = static_cast<int>(out.size());
                    members.push_back(w);
                } while (w != fr.v);
                out.push_back(members);
            }
            const int done = fr.v;
            frames.pop_back();
            if (!frames.empty()) {
                const auto p = static_cast<std::size_t>(frames.back().v);
                low[p] = std::min(low[p], low[static_cast<std::size_t>(done)]);
            }
        }
    }
    return comp;
}

// Shortest path inside one component from `from` to `to` (possibly empty).
std::vector<int> path_within(const Graph& g, const std::vector<int>& comp, int id, const EdgeFilter& keep, int from, int to) {
    std::map<int, int> via; // node -> edge that reached it
    std::deque<int> queue{from};
    via[from] = -1;
    while (!queue.empty()) {
        const int at = queue.front();
        queue.pop_front();
        if (at == to) break;
        const Node& n = g.nodes[static_cast<std::size_t>(at)];
        for (std::uint32_t ei = n.first_edge; ei < n.end_edge; ++ei) {
            const Edge& e = g.edges[ei];
            if (!keep(e) || comp[static_cast<std::size_t>(e.to)] != id || via.count(e.to)) continue;
            via[e.to] = static_cast<int>(ei);
            queue.push_back(e.to);
        }
    }
    std::vector<int> edges;
    for (int at = to; at != from;) {
        const int e = via.at(at);
        edges.push_back(e);
        at = g.edges[static_cast<std::size_t>(e)].from;
    }
    std::reverse(edges.begin(), edges.end());
    return edges;
}

// A lasso: the BFS path to the component's shallowest node, then a cycle
// inside the component through each of `through` (edge indices).
Trace lasso(const Ctx& c, const std::vector<int>& comp, int id, const std::vector<int>& members, const EdgeFilter& keep,
            const std::vector<int>& through) {
    int entry = members[0];
    for (int m : members)
        if (c.node(m).depth < c.node(entry).depth) entry = m;
    Trace t = c.path(entry);
    t.cycle_start = static_cast<int>(t.steps.size());
    int at = entry;
    auto walk = [&](int to) {
        for (int e : path_within(c.g, comp, id, keep, at, to)) append(t, c.g, c.g.edges[static_cast<std::size_t>(e)]);
        at = to;
    };
    for (int e : through) {
        walk(c.g.edges[static_cast<std::size_t>(e)].from);
        append(t, c.g, c.g.edges[static_cast<std::size_t>(e)]);
        at = c.g.edges[static_cast<std::size_t>(e)].to;
    }
    walk(entry);
    return t;
}

// The frozen worlds: every valuation of the sensors alone that can hold,
// in order of how much they hold, so the story is the simplest.
std::vector<std::uint16_t> frozen_worlds(std::uint16_t sensors) {
    std::vector<std::uint16_t> worlds;
    for (unsigned b = 0; b < kValuations; ++b)
        if ((b & ~sensors) == 0 && sensors_agree(Predicates{static_cast<std::uint16_t>(b)})) worlds.push_back(static_cast<std::uint16_t>(b));
    std::stable_sort(worlds.begin(), worlds.end(),
                     [](std::uint16_t a, std::uint16_t b) { return __builtin_popcount(a) < __builtin_popcount(b); });
    return worlds;
}

// The simplest of the frozen worlds that trap a cycle, those no smaller one
// does: "{obj} or {touch}".
std::string simplest_worlds(const std::vector<std::uint16_t>& traps) {
    std::string simplest;
    for (std::uint16_t w : traps) {
        const bool minimal = std::none_of(traps.begin(), traps.end(), [w](std::uint16_t u) {
            return u != w && (u & w) == u;
        });
        if (minimal) simplest += (simplest.empty() ? "" : " or ") + std::string("{") + to_string(Predicates{w}) + "}";
    }
    return simplest;
}

// --- trapped: transitions fire forever in a frozen world, no progress ---
CheckResult livelock(const Ctx& c) {
    CheckResult r{"livelock",
                  "no cycle of transitions, under constant " + sensor_names("/", "/") + " with battery fine and work time not "
                  "over, that never leaves home to search or starts a delivery",
                  {}};
    const std::uint16_t sensors = sensor_bits();
    std::map<std::set<int>, std::size_t> reported; // trapped leaves -> finding
    std::vector<std::vector<std::uint16_t>> worlds_of; // per finding: the frozen worlds that trap it
    const std::vector<std::uint16_t> worlds = frozen_worlds(sensors);
    // The edges a trap can use, by the world they fire in: one pass, not one per world.
    std::map<std::uint16_t, std::vector<std::uint32_t>> by_world;
    for (std::uint32_t ei = 0; ei < c.g.edges.size(); ++ei) {
        const Edge& e = c.g.edges[ei];
        if (e.row >= 0 && !c.f.progress[static_cast<std::size_t>(e.row)] && !e.v[Pred::batt_low] && !e.v[Pred::work_over])
            by_world[static_cast<std::uint16_t>(e.v.bits & sensors)].push_back(ei);
    }
    for (std::uint16_t world : worlds) {
        const EdgeFilter keep = [&](const Edge& e) {
            return e.row >= 0 && !c.f.progress[static_cast<std::size_t>(e.row)] && (e.v.bits & sensors) == world &&
                   !e.v[Pred::batt_low] && !e.v[Pred::work_over];
        };
        const auto bucket = by_world.find(world);
        if (bucket == by_world.end()) continue; // no edge fires in this world: no cycle
        std::vector<std::vector<int>> comps;
        const Subgraph sub = subgraph(c.g, bucket->second);
        const auto comp = components(c.g, sub, comps);
        for (std::size_t id = 0; id < comps.size(); ++id) {
            const auto& members = comps[id];
            int inner = -1; // an edge inside the component: it has a cycle
            for (int m : members)
                for (std::uint32_t i = sub.begin[static_cast<std::size_t>(m)]; i < sub.end[static_cast<std::size_t>(m)] && inner < 0; ++i)
                    if (comp[static_cast<std::size_t>(c.g.edges[sub.edges[i]].to)] == static_cast<int>(id))
                        inner = static_cast<int>(sub.edges[i]);
            if (inner < 0) continue;
            std::set<int> leaves;
            for (int m : members) leaves.insert(c.node(m).leaf);
            if (auto it = reported.find(leaves); it != reported.end()) {
                worlds_of[it->second].push_back(world);
                continue;
            }
            reported.emplace(leaves, r.findings.size());
            worlds_of.push_back({world});
            Finding f;
            f.summary = "trapped in " + state_list(c, leaves);
            f.trace = lasso(c, comp, static_cast<int>(id), members, keep, {inner});
            r.findings.push_back(f);
        }
    }
    // Name the simplest frozen worlds that trap it.
    for (std::size_t i = 0; i < r.findings.size(); ++i)
        r.findings[i].summary += " while " + simplest_worlds(worlds_of[i]) + " stays sensed (" + std::to_string(worlds_of[i].size()) +
                                 " of " + std::to_string(worlds.size()) + " frozen worlds trap it), battery fine, work time not over: the same "
                                 "transitions fire forever";
    return r;
}

// --- invariants, on every explored step (the list: verify/invariants.cpp) ---
std::vector<CheckResult> check_invariants(const Ctx& c) {
    std::vector<CheckResult> out;
    for (const auto& inv : spec::invariants()) {
        CheckResult r{inv.name, inv.title, {}};
        std::set<int> rows; // one finding per row that breaks it (or per state when no row fired)
        for (std::size_t ei = 0; ei < c.g.edges.size(); ++ei) {
            const Edge& e = c.g.edges[ei];
            if (!inv.broken(step_of(c.f.g, c.g, e))) continue;
            const int key = e.row >= 0 ? e.row : -1 - c.node(e.to).leaf;
            if (!rows.insert(key).second) continue;
            Finding f;
            f.summary = std::string(inv.what) + ": " +
                        (e.row >= 0 ? c.f.path(c.node(e.from).leaf) + " --" + named(c, e.row) + "--> " + c.f.path(c.node(e.to).leaf)
                                    : "in " + c.f.path(c.node(e.to).leaf)) +
                        " under {" + to_string(e.v) + "}";
            f.trace = c.path(e.from);
            append(f.trace, c.g, e);
            r.findings.push_back(f);
        }
        out.push_back(r);
    }
    return out;
}

// --- liveness under fairness ---
// A fair run that never reaches the goal exists iff some component of the
// pending part of the graph (goal edges removed) contains: an edge that is not
// a wait on a running timer (timers elapse), an edge where work time is over
// or a rest ends (time passes), and, if every state in it is a way home, an
// edge out of a phase that finds the hive (finds_hive: the hive is on the line, and homing steers for it).
CheckResult liveness(const Ctx& c, const char* name, const char* title, const std::function<bool(const Node&)>& pending,
                     const std::function<bool(const Edge&)>& allowed, const std::function<bool(const Edge&)>& goal,
                     const char* what) {
    CheckResult r{name, title, {}};
    const EdgeFilter keep = [&](const Edge& e) {
        return pending(c.node(e.from)) && pending(c.node(e.to)) && allowed(e) && !goal(e);
    };
    auto waits_on_timer = [&](const Edge& e) {
        const auto t = timer_of(c.phase_at(e.from));
        return e.row < 0 && t && !e.v[*t];
    };
    auto time_passes = [&](const Edge& e) {
        return e.v[Pred::work_over] || (e.row >= 0 && c.phase_at(e.from) == Phase::Rest);
    };
    auto sees_hive_on_line = [&](const Edge& e) { return finds_hive(c.phase_at(e.from)) && e.v[Pred::hive]; };
    std::vector<std::vector<int>> comps;
    const auto comp = components(c.g, subgraph(c.g, keep), comps);
    std::set<std::set<int>> reported;
    for (std::size_t id = 0; id < comps.size(); ++id) {
        int fair = -1, passes = -1, hive = -1;
        bool all_home = true;
        for (int m : comps[id]) {
            all_home = all_home && c.f.heads_home[static_cast<std::size_t>(c.node(m).leaf)];
            const Node& n = c.node(m);
            for (std::uint32_t ei = n.first_edge; ei < n.end_edge; ++ei) {
                const Edge& e = c.g.edges[ei];
                if (!keep(e) || comp[static_cast<std::size_t>(e.to)] != static_cast<int>(id)) continue;
                if (fair < 0 && !waits_on_timer(e)) fair = static_cast<int>(ei);
                if (passes < 0 && time_passes(e)) passes = static_cast<int>(ei);
                if (hive < 0 && sees_hive_on_line(e)) hive = static_cast<int>(ei);
            }
        }
        if (fair < 0 || passes < 0 || (all_home && hive < 0)) continue;
        std::set<int> leaves;
        for (int m : comps[id]) leaves.insert(c.node(m).leaf);
        if (!reported.insert(leaves).second) continue;
        std::vector<int> through{fair, passes};
        if (hive >= 0) through.push_back(hive);
        Finding f;
        f.summary = std::string(what) + ": a fair run cycles through " + state_list(c, leaves) + " forever";
        f.trace = lasso(c, comp, static_cast<int>(id), comps[id], keep, through);
        r.findings.push_back(f);
    }
    return r;
}

} // namespace

bool Report::holds() const {
    return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.holds(); }) &&
           std::all_of(requirements.begin(), requirements.end(), [](const RequirementResult& q) { return q.holds(); });
}

Report check_chart(const Chart& chart) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    auto initial = chart.clone();
    initial->restart();
    const ChartFacts facts(initial->graph());
    const Graph g = explore(*initial, facts);
    const auto t1 = clock::now();
    const Ctx c{facts, g};

    Report r;
    r.chart = facts.g.name;
    r.initial_leaf = g.nodes[0].leaf;
    r.configurations = g.configurations;
    r.nodes = g.nodes.size();
    r.pairs = g.edges.size();
    r.transitions = g.transitions;
    r.checks.push_back(unreachable(c));
    r.checks.push_back(conflict(c));
    r.checks.push_back(deadlock(c));
    r.checks.push_back(livelock(c));
    for (auto& inv : check_invariants(c)) r.checks.push_back(std::move(inv));
    r.checks.push_back(liveness(
        c, "live.grasp-released", "with the battery fine, an object grasped is eventually released at the hive",
        [&](const Node& n) { return n.env.holding && !facts.g.states[static_cast<std::size_t>(n.leaf)].delivers; },
        [](const Edge& e) { return e.v[Pred::obj] && !e.v[Pred::batt_low]; },
        [&](const Edge& e) { return facts.g.states[static_cast<std::size_t>(c.node(e.to).leaf)].delivers && e.v[Pred::hive]; },
        "the object is never released at the hive"));
    r.checks.push_back(liveness(
        c, "live.battery-stops-home", "low battery eventually ends stopped at home",
        [&](const Node& n) { return n.env.batt && facts.phase(n.leaf) != Phase::Stopped; },
        [](const Edge&) { return true; }, [&](const Edge& e) { return c.phase_at(e.to) == Phase::Stopped; },
        "the robot never stops at home"));
    r.requirements = check_requirements(facts, g);
    const auto t2 = clock::now();
    r.explore_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    r.check_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    return r;
}

} // namespace forager::verify
