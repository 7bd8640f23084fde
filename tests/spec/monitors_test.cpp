// The run-time monitors (spec/monitors.hpp) against the checker they are made
// from: on every step the explorer visits they fire exactly where its checks
// find something; the checker's counterexamples fire their monitor at their
// last step; each assumption's monitor fires alone on a world that breaks it,
// at that tick, and stays quiet on one that keeps it.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "mutation_catalog.hpp"
#include "spec/invariants.hpp"
#include "spec/monitors.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/explore.hpp"
#include "verify/trace.hpp"

using namespace forager;
using spec::Monitors;
using spec::Violation;

namespace {

// Logic only: ticks 1 us apart, so no time bound can be reached.
constexpr double kLogicDt = 1e-6;

std::set<std::string> names(const Monitors& m, const std::vector<Violation>& v) {
    std::set<std::string> out;
    for (const auto& x : v) out.insert(m.list()[x.monitor].name);
    return out;
}

bool per_tick_assumption(const std::string& name) {
    const spec::Assumption* a = spec::find_assumption(name);
    return a != nullptr && a->broken != nullptr;
}

struct Subject {
    std::string name;
    std::unique_ptr<Chart> chart;
};

// The shipped charts and every mutant of the suite.
std::vector<Subject> subjects() {
    std::vector<Subject> out;
    for (const auto& name : chart_names()) out.push_back({name, make_chart(name)});
    for (const auto& m : mutation::mutants()) out.push_back({std::string("mutant ") + m.name, m.make()});
    return out;
}

// A finding's key as check_invariants keeps them: the row, or the state reached when no row fired.
int invariant_key(const verify::TraceStep& last) { return last.row >= 0 ? last.row : -1 - last.leaf; }

// The leaf a finding's last step left.
int from_leaf(const verify::Trace& t, int initial) {
    return t.steps.size() >= 2 ? t.steps[t.steps.size() - 2].leaf : initial;
}

} // namespace

// Every (configuration, valuation) pair the explorer visits, fed to the
// monitors from that configuration: invariants fire on exactly the rows (or
// states) the checker reports, requirements from exactly the leaves it
// reports, and no per-tick assumption fires on a visited pair.
TEST(Monitors, AgreeWithTheCheckerOnEveryExploredStep) {
    const Params params;
    for (const auto& subject : subjects()) {
        SCOPED_TRACE(subject.name);
        auto chart = subject.chart->clone();
        chart->restart();
        const verify::ChartFacts facts(chart->graph());
        const verify::Graph g = verify::explore(*chart, facts);
        const verify::Report report = verify::check_chart(*chart);
        Monitors m(facts.g, params, spec::Bounds{});
        std::map<std::string, std::set<int>> fired; // monitor -> keys (invariant) or from-leaves (requirement)
        std::vector<Violation> out;
        for (const auto& e : g.edges) {
            const auto& from = g.nodes[static_cast<std::size_t>(e.from)];
            const auto& to = g.nodes[static_cast<std::size_t>(e.to)];
            m.restore(from.leaf, from.env);
            out.clear();
            m.observe(0, e.v, e.row, to.leaf, out);
            for (const auto& v : out) {
                const auto& info = m.list()[v.monitor];
                ASSERT_FALSE(per_tick_assumption(info.name)) << info.name << " on an explored step: " << v.what;
                if (info.kind == spec::MonitorKind::invariant) fired[info.name].insert(e.row >= 0 ? e.row : -1 - to.leaf);
                if (info.kind == spec::MonitorKind::requirement) fired[info.name].insert(from.leaf);
            }
        }
        const int initial = g.nodes[0].leaf;
        for (const auto& inv : spec::invariants()) {
            std::set<int> found;
            for (const auto& c : report.checks)
                if (c.name == inv.name)
                    for (const auto& f : c.findings) found.insert(invariant_key(f.trace.steps.back()));
            EXPECT_EQ(fired[inv.name], found) << inv.name;
        }
        for (const auto& q : report.requirements) {
            if (q.not_applicable) {
                EXPECT_THROW(m.index_of(q.req->id), std::out_of_range) << q.req->id << " is not for this chart";
                continue;
            }
            std::set<int> found;
            for (const auto& f : q.check.findings) found.insert(from_leaf(f.trace, initial));
            EXPECT_EQ(fired[q.req->id], found) << q.req->id;
        }
    }
}

// Every valuation the explorer does not admit at a configuration fires the
// per-tick assumptions that forbid it, and only those; every admitted one
// fires none (every 61st valuation at each distinct (phase, environment)).
TEST(Monitors, PerTickAssumptionsFireExactlyOnWhatTheExplorerDoesNotAdmit) {
    const Params params;
    for (const auto& name : {"paper", "fixed"}) {
        SCOPED_TRACE(name);
        auto chart = make_chart(name);
        const verify::ChartFacts facts(chart->graph());
        const verify::Graph g = verify::explore(*chart, facts);
        Monitors m(facts.g, params, spec::Bounds{});
        std::set<std::pair<int, int>> done;
        std::vector<Violation> out;
        auto scratch = chart->clone();
        for (std::size_t n = 0; n < g.nodes.size(); ++n) {
            const auto& node = g.nodes[n];
            const Phase phase = facts.phase(node.leaf);
            if (!done.insert({static_cast<int>(phase), node.env.bits()}).second) continue;
            for (unsigned b = 0; b < verify::kValuations; b += 61) {
                const Predicates v{static_cast<std::uint16_t>(b)};
                scratch->copy_from(*g.charts[n]);
                const int row = scratch->step(v);
                m.restore(node.leaf, node.env);
                out.clear();
                m.observe(0, v, row, scratch->active().leaf(), out);
                std::set<std::string> assumptions;
                for (const auto& x : names(m, out))
                    if (per_tick_assumption(x)) assumptions.insert(x);
                std::set<std::string> broken;
                for (const auto& a : spec::assumptions())
                    if (a.broken && a.broken(node.env, phase, v)) broken.insert(a.name);
                ASSERT_EQ(assumptions, broken) << facts.path(node.leaf) << " {" << to_string(v) << "}";
                ASSERT_EQ(spec::admissible(node.env, phase, v), assumptions.empty()) << facts.path(node.leaf) << " {" << to_string(v) << "}";
            }
        }
    }
}

// The checker's counterexample for an invariant or a requirement, replayed
// from the initial configuration as a run: its monitor fires at the last
// step. (It may fire before too: the path to one row's break can pass
// another row's, which the checker reports as a finding of its own.)
TEST(Monitors, CounterexamplesFireTheirMonitorAtTheirLastStep) {
    const Params params;
    int replayed = 0;
    std::set<std::string> shown;
    for (const auto& subject : subjects()) {
        SCOPED_TRACE(subject.name);
        const verify::Report report = verify::check_chart(*subject.chart);
        const Monitors pristine(subject.chart->graph(), params, spec::Bounds{}); // copied per replay
        auto replay = [&](const std::string& monitor, const verify::Trace& t) {
            auto chart = subject.chart->clone();
            chart->restart();
            Monitors m = pristine;
            const std::size_t id = m.index_of(monitor);
            std::vector<Violation> out;
            for (std::size_t i = 0; i < t.steps.size(); ++i) {
                out.clear();
                const int row = chart->step(t.steps[i].v);
                ASSERT_EQ(row, t.steps[i].row) << "the chart replays the trace";
                m.observe(static_cast<double>(i) * kLogicDt, t.steps[i].v, row, chart->active().leaf(), out);
                if (i + 1 < t.steps.size()) continue;
                const bool here = std::any_of(out.begin(), out.end(), [&](const Violation& v) { return v.monitor == id; });
                EXPECT_TRUE(here) << monitor << " silent at the last of " << t.steps.size() << " steps";
                shown.insert(monitor);
            }
            ++replayed;
        };
        for (const auto& c : report.checks)
            if (c.name.rfind("inv.", 0) == 0)
                for (const auto& f : c.findings) replay(c.name, f.trace);
        for (const auto& q : report.requirements)
            if (!q.not_applicable)
                for (const auto& f : q.check.findings) replay(q.req->id, f.trace);
    }
    EXPECT_GE(replayed, 20) << "the paper chart and the mutants break invariants and requirements";
    for (const auto& inv : spec::invariants()) EXPECT_EQ(shown.count(inv.name), 1u) << "no chart or mutant breaks " << inv.name;
}

// Every requirement's monitor, on a step that breaks it: from a configuration
// the explorer reached in its scope, under a valuation of its condition there
// that the explorer fed, into a leaf outside its response (what a chart that
// broke it would do). The requirements no shipped chart or mutant breaks are
// shown firing here.
TEST(Monitors, EveryRequirementFiresOnAStepThatBreaksIt) {
    const Params params;
    for (const auto& name : {"paper", "fixed"}) {
        SCOPED_TRACE(name);
        auto chart = make_chart(name);
        const verify::ChartFacts facts(chart->graph());
        const verify::Graph g = verify::explore(*chart, facts);
        Monitors m(facts.g, params, spec::Bounds{});
        std::vector<Violation> out;
        for (const auto& r : spec::requirements()) {
            if (spec::not_applicable(r, name)) continue;
            SCOPED_TRACE(r.id);
            const spec::ResolvedRequirement x = spec::resolve(r, facts.g);
            const std::size_t id = m.index_of(r.id);
            bool shown = false;
            for (const auto& e : g.edges) {
                const auto& from = g.nodes[static_cast<std::size_t>(e.from)];
                const auto before = static_cast<std::size_t>(from.leaf);
                if (!x.scope[before] || !x.upon[before]->contains(e.v)) continue;
                for (std::size_t other = 1; other < facts.g.states.size() && !shown; ++other) {
                    if (facts.g.states[other].composite || x.response[other] || (x.remains && other == before)) continue;
                    m.restore(from.leaf, from.env);
                    out.clear();
                    m.observe(0, e.v, -1, static_cast<int>(other), out);
                    shown = std::any_of(out.begin(), out.end(), [&](const Violation& v) { return v.monitor == id; });
                    EXPECT_TRUE(shown) << "from " << facts.path(from.leaf) << " under {" << to_string(e.v) << "} into "
                                       << facts.path(static_cast<int>(other));
                }
                if (shown) break;
            }
            EXPECT_TRUE(shown) << "its condition never holds in its scope on an explored step";
        }
    }
}
