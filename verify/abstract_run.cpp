#include "verify/abstract_run.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "spec/invariants.hpp"

namespace forager::verify {
namespace {

// A property and the checks whose failure it can be, most specific first.
struct PropertyChecks {
    const char* property;
    std::vector<std::string> checks;
};

const std::vector<PropertyChecks>& property_table() {
    static const std::vector<PropertyChecks> table = {
        {"inside", {"inv.no-backoff-restart-by-edge"}},
        {"no-loss", {}},
        {"no-stuck", {"livelock", "deadlock", "live.grasp-released", "live.battery-stops-home"}},
        {"delivers", {"live.grasp-released", "inv.no-wander-holding", "livelock", "deadlock"}},
        {"released-at-home", {"inv.release-at-hive"}},
        {"battery-home", {"inv.battery-heads-home", "live.battery-stops-home", "deadlock"}},
    };
    return table;
}

// The assumption a valuation breaks and what the world did, in words.
struct Break {
    std::string name; // "" when v is admissible
    std::string what; // "backoff_done held in Search/Wander"
};

Break find_break(const Env& e, Phase phase, Predicates v, const std::string& where) {
    const Assumption* a = spec::first_broken(e, phase, v);
    if (!a) return {};
    return {a->name, a->what(e, phase, v, where)};
}

// One tick of the physical run, replayed through the chart and the environment model.
struct RunStep {
    Predicates v;
    int row = -1;            // the row that fired, -1 if none
    int from_leaf = -1;      // the active leaf before the tick
    int to_leaf = -1;        // ... and after it
    Env from_env;            // what the environment model remembers before the tick
    Env to_env;              // ... and after it
    int node = -1;           // the explored node (from_leaf, from_env); -1: the run is off the checker's graph
    Break broken;            // the assumption v breaks there
    unsigned invariants = 0; // bit i: invariants()[i] is broken by this step
    bool on_model() const { return node >= 0 && broken.name.empty(); }
};

// Which invariants a replayed step breaks.
unsigned broken_invariants(const ChartFacts& f, const RunStep& s) {
    const spec::Step step{f.g, s.from_leaf, s.to_leaf, s.v, s.row, s.to_env.holding};
    unsigned bits = 0;
    const auto& list = spec::invariants();
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].broken(step)) bits |= 1u << i;
    return bits;
}

std::vector<RunStep> walk(const AbstractModel& m, Chart& chart, const std::vector<Predicates>& ticks, std::size_t last) {
    const ChartFacts& f = m.facts();
    chart.restart();
    std::vector<RunStep> run;
    run.reserve(last + 1);
    Env env;
    for (std::size_t i = 0; i <= last; ++i) {
        RunStep s;
        s.v = ticks[i];
        s.from_leaf = chart.active().leaf();
        s.from_env = env;
        s.node = m.node_of(s.from_leaf, env);
        const Phase before = f.phase(s.from_leaf);
        s.broken = find_break(env, before, s.v, f.path(s.from_leaf));
        s.row = chart.step(s.v);
        s.to_leaf = chart.active().leaf();
        s.to_env = env = next_env(env, before, f.phase(s.to_leaf), s.v, s.row >= 0);
        s.invariants = broken_invariants(f, s);
        run.push_back(s);
    }
    return run;
}

// The checker's counterexample for an on-model step: the BFS path to its node and its edge.
Trace checker_trace(const AbstractModel& m, const RunStep& s) {
    const Graph& g = m.graph();
    const Node& n = g.nodes[static_cast<std::size_t>(s.node)];
    for (std::uint32_t ei = n.first_edge; ei < n.end_edge; ++ei) {
        const Edge& e = g.edges[ei];
        if (e.v != s.v) continue;
        if (e.row != s.row || g.nodes[static_cast<std::size_t>(e.to)].leaf != s.to_leaf)
            throw std::logic_error("abstract run: the chart did not repeat the explored step from " + m.facts().path(s.from_leaf));
        Trace t = path_to(g, s.node);
        append(t, g, e);
        return t;
    }
    throw std::logic_error("abstract run: an admissible valuation is missing from the explored graph at " + m.facts().path(s.from_leaf));
}

// The window: the `window` ticks ending at the failure tick (at least that tick).
struct Window {
    std::size_t lo = 0;
    std::size_t hi = 0; // the failure tick
};

bool explains(const std::string& property, const std::string& check) {
    const auto& checks = checks_explaining(property);
    return std::find(checks.begin(), checks.end(), check) != checks.end();
}

std::string step_words(const ChartFacts& f, const RunStep& s) {
    if (s.row < 0) return "in " + f.path(s.to_leaf) + " under {" + to_string(s.v) + "}";
    return f.path(s.from_leaf) + " --'" + f.g.rows[static_cast<std::size_t>(s.row)].guard + "'--> " + f.path(s.to_leaf) +
           " under {" + to_string(s.v) + "}";
}

// The last step at or before tick `at` whose valuation broke an assumption, or none.
const RunStep* last_break(const std::vector<RunStep>& run, std::size_t at) {
    for (std::size_t i = at + 1; i-- > 0;)
        if (!run[i].broken.name.empty()) return &run[i];
    return nullptr;
}

AbstractVerdict assumption_verdict(const std::vector<RunStep>& run, const RunStep& b, const std::string& then) {
    AbstractVerdict out;
    out.cls = FailureClass::Assumption;
    out.check = b.broken.name;
    out.tick = static_cast<long>(&b - run.data());
    out.summary = "the world broke " + b.broken.name + " at tick " + std::to_string(out.tick) + ": " + b.broken.what + then;
    return out;
}

// The report's finding of `check` for the same break as step s (check_invariants
// keeps one per row that breaks it, or per state reached when no row fired).
const Finding* reported_break(const Report& r, const std::string& check, const RunStep& s) {
    for (const auto& c : r.checks) {
        if (c.name != check) continue;
        for (const auto& f : c.findings) {
            const TraceStep& last = f.trace.steps.back();
            if (last.row == s.row && (s.row >= 0 || last.leaf == s.to_leaf)) return &f;
        }
    }
    return nullptr;
}

std::string steps_words(std::size_t n) { return std::to_string(n) + (n == 1 ? " step" : " steps"); }

// Invariant `name` broken by run[i]: chart-logic when the checker saw the same break
// (on its graph: the BFS path to the step's node and its edge; off it: the report's
// finding for the same row), else the world's broken assumption led the chart there.
AbstractVerdict invariant_break(const AbstractModel& m, const std::vector<RunStep>& run, std::size_t i, const spec::Invariant& inv) {
    const RunStep& s = run[i];
    const std::string words = std::string(inv.what) + ": " + step_words(m.facts(), s);
    AbstractVerdict out;
    out.cls = FailureClass::ChartLogic;
    out.check = inv.name;
    out.tick = static_cast<long>(i);
    out.summary = "the chart broke " + out.check + " at tick " + std::to_string(i) + ", " + words;
    if (s.on_model()) {
        out.counterexample = checker_trace(m, s);
        out.summary += "; the checker's counterexample reaches it in " + steps_words(out.counterexample.steps.size());
        return out;
    }
    const RunStep* b = last_break(run, i);
    if (!b) throw std::logic_error("abstract run: off the explored graph with every step admissible");
    const std::string world = "the world broke " + b->broken.name + " at tick " + std::to_string(b - run.data()) + " (" +
                              b->broken.what + ")";
    if (const Finding* f = reported_break(m.report(), inv.name, s)) {
        out.counterexample = f->trace;
        out.summary += "; off the checker's model (" + world + "), but the checker's finding for the same row shows it in " +
                       steps_words(f->trace.steps.size());
        return out;
    }
    return assumption_verdict(run, *b, "; off the checker's model, the chart then broke " + std::string(inv.name) + " at tick " +
                                           std::to_string(i) + " (" + words + "), which no admissible run does");
}

// Phase (a): an invariant that explains the property, broken within the window (the latest).
bool invariant_verdict(const AbstractModel& m, const std::vector<RunStep>& run, Window w, const std::string& property,
                       AbstractVerdict& out) {
    const auto& list = spec::invariants();
    for (std::size_t i = w.hi + 1; i-- > w.lo;)
        for (std::size_t k = 0; k < list.size(); ++k)
            if ((run[i].invariants >> k & 1u) && explains(property, list[k].name)) {
                out = invariant_break(m, run, i, list[k]);
                return true;
            }
    return false;
}


// The lasso cycle of a finding: the leaves it passes and the rows that fire in it.
struct Cycle {
    std::set<int> leaves;
    std::set<int> rows;
};

Cycle cycle_of(const Trace& t) {
    Cycle c;
    for (std::size_t i = static_cast<std::size_t>(t.cycle_start); i < t.steps.size(); ++i) {
        c.leaves.insert(t.steps[i].leaf);
        if (t.steps[i].row >= 0) c.rows.insert(t.steps[i].row);
    }
    return c;
}

// Whether a replayed step stays on the finding's cycle, in the part of the graph
// its check is about (liveness: still holding, or battery low and not stopped), no progress.
bool on_cycle(const ChartFacts& f, const std::string& check, const Cycle& c, const RunStep& s) {
    if (!c.leaves.count(s.from_leaf) || !c.leaves.count(s.to_leaf)) return false;
    if (s.row >= 0 && (!c.rows.count(s.row) || f.progress[static_cast<std::size_t>(s.row)])) return false;
    if (check == "live.grasp-released")
        return s.from_env.holding && !f.g.states[static_cast<std::size_t>(s.from_leaf)].delivers;
    if (check == "live.battery-stops-home") return s.from_env.batt && f.phase(s.from_leaf) != Phase::Stopped;
    return true;
}

// The first tick of the longest stretch ending at the failure tick that stays on the cycle.
std::size_t stays_since(const ChartFacts& f, const std::string& check, const Cycle& c, const std::vector<RunStep>& run,
                        std::size_t hi) {
    std::size_t start = hi + 1;
    while (start > 0 && on_cycle(f, check, c, run[start - 1])) --start;
    return start;
}

bool fires_in(const std::vector<RunStep>& run, Window w) {
    for (std::size_t i = w.lo; i <= w.hi; ++i)
        if (run[i].row >= 0) return true;
    return false;
}

// Phase (b): the whole window on the lasso cycle of a deadlock, livelock or liveness
// finding that explains the property (a livelock's window fires rows: it is not a wait).
bool cycle_verdict(const AbstractModel& m, const std::vector<RunStep>& run, Window w, const std::string& property,
                   AbstractVerdict& out) {
    for (const auto& check : checks_explaining(property)) {
        for (const auto& result : m.report().checks) {
            if (result.name != check) continue;
            for (const auto& finding : result.findings) {
                if (finding.trace.cycle_start < 0) continue;
                const std::size_t since = stays_since(m.facts(), check, cycle_of(finding.trace), run, w.hi);
                if (since > w.lo || (check == "livelock" && !fires_in(run, w))) continue;
                out.cls = FailureClass::ChartLogic;
                out.check = check;
                out.tick = static_cast<long>(since);
                out.counterexample = finding.trace;
                out.summary = "from tick " + std::to_string(since) + " to the failure the chart stays on the cycle of the checker's " +
                              check + " counterexample, no progress: " + finding.summary;
                return true;
            }
        }
    }
    return false;
}

} // namespace

const char* class_name(FailureClass c) {
    switch (c) {
    case FailureClass::ChartLogic: return "chart-logic";
    case FailureClass::Assumption: return "assumption";
    case FailureClass::Physical: return "physical";
    }
    return "?";
}

const std::vector<std::string>& physical_properties() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& p : property_table()) out.emplace_back(p.property);
        return out;
    }();
    return names;
}

const std::vector<std::string>& checks_explaining(const std::string& property) {
    for (const auto& p : property_table())
        if (property == p.property) return p.checks;
    throw std::invalid_argument("unknown property '" + property + "' (known: inside, no-loss, no-stuck, delivers, "
                                "released-at-home, battery-home)");
}

std::string property_showing(const std::string& check) {
    static const std::vector<std::pair<std::string, std::string>> shown = {
        {"livelock", "no-stuck"},
        {"deadlock", "no-stuck"},
        {"inv.release-at-hive", "released-at-home"},
        {"inv.battery-heads-home", "battery-home"},
        {"live.battery-stops-home", "battery-home"},
        {"inv.no-backoff-restart-by-edge", "inside"},
        {"live.grasp-released", "delivers"},
        {"inv.no-wander-holding", "delivers"},
    };
    for (const auto& [c, p] : shown)
        if (c == check) return p;
    return "";
}

std::string broken_assumption(const Env& e, Phase phase, Predicates v) { return find_break(e, phase, v, "").name; }


namespace {
std::unique_ptr<Chart> restarted(const Chart& chart) {
    auto copy = chart.clone();
    copy->restart();
    return copy;
}

std::uint32_t node_key(int leaf, const Env& e) { return static_cast<std::uint32_t>(leaf) << 8 | e.bits(); }

AbstractVerdict physical_verdict(const std::vector<RunStep>& run, Window w) {
    AbstractVerdict out;
    const RunStep* earlier = nullptr;
    for (std::size_t i = 0; i < w.lo && !earlier; ++i)
        if (!run[i].broken.name.empty()) earlier = &run[i];
    if (!earlier) {
        out.summary = "the chart did what was checked: every step admissible, no check broken: geometry, sensing or strategy";
        return out;
    }
    out.summary = "no check broken and every step of the window admissible: geometry, sensing or strategy (earlier, at tick " +
                  std::to_string(earlier - run.data()) + ", the world broke " + earlier->broken.name + ": " +
                  earlier->broken.what + ")";
    return out;
}
} // namespace

AbstractModel::AbstractModel(const Chart& chart)
    : chart_(restarted(chart)), facts_(chart_->graph()), graph_(explore(*chart_, facts_)), report_(check_chart(*chart_)) {
    for (std::size_t n = 0; n < graph_.nodes.size(); ++n)
        index_.emplace(node_key(graph_.nodes[n].leaf, graph_.nodes[n].env), static_cast<int>(n));
}

int AbstractModel::node_of(int leaf, const Env& e) const {
    const auto it = index_.find(node_key(leaf, e));
    return it == index_.end() ? -1 : it->second;
}

AbstractVerdict AbstractModel::classify(const std::vector<Predicates>& ticks, std::size_t failure_tick, std::size_t window,
                                        const std::string& property) const {
    checks_explaining(property); // throws for an unknown property
    if (failure_tick >= ticks.size())
        throw std::invalid_argument("failure tick " + std::to_string(failure_tick) + " is past the run's " +
                                    std::to_string(ticks.size()) + " ticks");
    auto chart = chart_->clone();
    const std::vector<RunStep> run = walk(*this, *chart, ticks, failure_tick);
    const Window w{failure_tick + 1 - std::min(std::max<std::size_t>(window, 1), failure_tick + 1), failure_tick};
    AbstractVerdict out;
    if (invariant_verdict(*this, run, w, property, out) || cycle_verdict(*this, run, w, property, out)) return out;
    for (std::size_t i = w.lo; i <= w.hi; ++i)
        if (!run[i].broken.name.empty())
            return assumption_verdict(run, run[i], ", within the failure's window (ticks " + std::to_string(w.lo) + "-" +
                                                       std::to_string(w.hi) + ")");
    return physical_verdict(run, w);
}

AbstractVerdict classify_run(const Chart& chart, const std::vector<Predicates>& ticks, std::size_t failure_tick,
                             std::size_t window, const std::string& property) {
    return AbstractModel(chart).classify(ticks, failure_tick, window, property);
}
} // namespace forager::verify
