// Each assumption's run-time monitor (spec/monitors.hpp) on a run that
// breaks it and on one that keeps it: the per-tick assumptions on worlds the
// explorer finds, the bounded liveness forms on runs of the real chart with
// the controller's clocks (docs/assurance.md gives the bounds).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "spec/monitors.hpp"
#include "statecharts/charts.hpp"
#include "verify/explore.hpp"
#include "verify/trace.hpp"

using namespace forager;
using spec::Monitors;
using spec::Violation;

namespace {

Predicates with(std::initializer_list<Pred> ps) {
    Predicates v;
    for (Pred p : ps) v.set(p);
    return v;
}

// A chart run tick by tick at 50 Hz, its clocks as the Controller keeps them
// (the leaf's timer, work_over), the sensors given; every violation kept.
struct ChartRun {
    explicit ChartRun(const std::string& name)
        : chart(make_chart(name)), monitors(this->chart->graph(), params, spec::bounds_of(params, kDt)) {}

    static constexpr double kDt = 0.02;
    Params params;
    std::unique_ptr<Chart> chart;
    Monitors monitors;
    bool timers = true;     // false: the leaf's timer never elapses
    bool work_clock = true; // false: work_over never holds
    double t = 0, entered = 0, work_start = 0;
    long ticks = 0;
    std::vector<Violation> all;

    std::string leaf() const { return chart->active_path(); }
    Phase phase() const { return chart->graph().states[static_cast<std::size_t>(chart->active().leaf())].phase; }

    // One tick; returns what fired on it.
    std::vector<Violation> tick(Predicates sensors) {
        const Phase before = phase();
        Predicates v = sensors;
        if (work_clock && t - work_start >= params.work_s) v.set(Pred::work_over);
        if (const auto timer = timer_of(before); timer && timers && t - entered >= timer_length(*timer, params)) v.set(*timer);
        const int row = chart->step(v);
        std::vector<Violation> out;
        monitors.observe(t, v, row, chart->active().leaf(), out);
        if (row >= 0) {
            if (before == Phase::Rest && phase() != Phase::Rest) work_start = t;
            entered = t;
        }
        all.insert(all.end(), out.begin(), out.end());
        ++ticks;
        t = static_cast<double>(ticks) * kDt;
        return out;
    }
    // Ticks under `sensors` for `seconds`.
    void hold(Predicates sensors, double seconds) {
        for (const double end = t + seconds; t < end - 1e-9;) tick(sensors);
    }
    // Ticks under `sensors` until the active path starts with `prefix` (at most 60 s).
    void until(Predicates sensors, const std::string& prefix) {
        for (const double end = t + 60; leaf().rfind(prefix, 0) != 0; tick(sensors))
            if (t > end) throw std::runtime_error("never reached " + prefix + ", in " + leaf());
    }
    std::set<std::string> fired() const {
        std::set<std::string> s;
        for (const auto& v : all) s.insert(monitors.list()[v.monitor].name);
        return s;
    }
    const Violation* first(const std::string& name) const {
        for (const auto& v : all)
            if (monitors.list()[v.monitor].name == name) return &v;
        return nullptr;
    }
};

// fixed carrying an object on its way home: grasped in the open.
void carry(ChartRun& r) {
    r.until(with({Pred::obj}), "Grasp");
    r.until(with({Pred::obj}), "Return");
}

} // namespace

TEST(BoundedMonitors, FairTimersFiresWhenALeafsTimerOverstaysItsLengthPlusATick) {
    ChartRun r("fixed");
    r.tick({});
    r.until(with({Pred::edge}), "Search/AvoidEdges/Reverse");
    const double entered = r.entered;
    r.timers = false;
    r.hold({}, 2);
    ASSERT_EQ(r.fired(), std::set<std::string>{"fair-timers"});
    const Violation* v = r.first("fair-timers");
    // reverse_s is 1 s: 1.02 s is still within the bound, 1.04 s is not.
    EXPECT_NEAR(v->t - entered, 1.04, 1e-6) << v->what;
    EXPECT_NE(v->what.find("reverse_done still false"), std::string::npos) << v->what;
}

TEST(BoundedMonitors, FairTimersQuietWhenTheTimersElapse) {
    ChartRun r("fixed");
    r.tick({});
    r.until(with({Pred::edge}), "Search/AvoidEdges/Reverse");
    r.hold({}, 10);
    EXPECT_EQ(r.fired().count("fair-timers"), 0u);
}

TEST(BoundedMonitors, FairTimersFiresWhenWorkTimeOutlastsFiveMinutesPlusATick) {
    ChartRun r("fixed");
    r.work_clock = false;
    r.hold({}, 301);
    const Violation* v = r.first("fair-timers");
    ASSERT_NE(v, nullptr);
    EXPECT_NEAR(v->t, 300.04, 1e-6) << v->what;
    EXPECT_NE(v->what.find("work_over still false"), std::string::npos) << v->what;
    ChartRun quiet("fixed");
    quiet.hold({}, 301);
    EXPECT_EQ(quiet.first("fair-timers"), nullptr);
}

TEST(BoundedMonitors, ObjectKeptFiresWhenTheGripperLightLosesTheObjectOnTheWayHome) {
    ChartRun r("fixed");
    carry(r);
    r.hold(with({Pred::obj}), 1);
    ASSERT_TRUE(r.all.empty());
    const long at = r.ticks;
    const auto out = r.tick({});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(r.monitors.list()[out[0].monitor].name, "object-kept");
    EXPECT_EQ(out[0].tick, at);
}

TEST(BoundedMonitors, ObjectKeptQuietWhenTheObjectIsReleasedAtTheHive) {
    ChartRun r("fixed");
    carry(r);
    r.hold(with({Pred::obj}), 1);
    r.until(with({Pred::obj, Pred::hive, Pred::near_hive}), "Release");
    r.hold(with({Pred::hive, Pred::near_hive}), 3); // the gripper opens: the object is let go
    EXPECT_TRUE(r.all.empty()) << r.monitors.list()[r.all[0].monitor].name << ": " << r.all[0].what;
}

TEST(BoundedMonitors, FairReturnFiresWhenNoHiveComesWithinItsBound) {
    ChartRun r("fixed");
    carry(r);
    double since = spec::finds_hive(r.phase()) ? r.t - ChartRun::kDt : -1; // the way home's first tick
    for (double end = r.t + 130; r.t < end;) {
        r.tick(with({Pred::obj}));
        if (since < 0 && spec::finds_hive(r.phase())) since = r.t - ChartRun::kDt;
    }
    ASSERT_EQ(r.fired(), std::set<std::string>{"fair-return"});
    const Violation* v = r.first("fair-return");
    EXPECT_GT(v->t - since, r.params.fair_return_s);
    EXPECT_LE(v->t - since, r.params.fair_return_s + ChartRun::kDt + 1e-6) << v->what;
}

TEST(BoundedMonitors, FairReturnQuietWhenTheHiveComesInTime) {
    ChartRun r("fixed");
    carry(r);
    r.hold(with({Pred::obj}), 110);
    r.until(with({Pred::obj, Pred::hive, Pred::near_hive}), "Release");
    r.hold(with({Pred::obj}), 30);
    EXPECT_EQ(r.first("fair-return"), nullptr);
}

TEST(BoundedMonitors, FrozenWorldFiresOnThePapersBackoffRestartedTickAfterTick) {
    ChartRun r("paper");
    r.tick({});
    r.tick(with({Pred::edge}));
    ASSERT_EQ(r.leaf(), "Search/Avoid/Backoff");
    EXPECT_TRUE(r.all.empty());
    const auto out = r.tick(with({Pred::edge})); // N2 restarts the backoff: a cycle under {edge}
    std::set<std::string> names;
    for (const auto& v : out) names.insert(r.monitors.list()[v.monitor].name);
    EXPECT_EQ(names, (std::set<std::string>{"frozen-world", "inv.no-backoff-restart-by-edge"}));
}

// fixed under a line or a bumper that stays: its maneuvers wait out their
// timers (Reverse, then a Turn a press sends back to Reverse), so no cycle
// fires on consecutive ticks: not a trap, and quiet.
TEST(BoundedMonitors, FrozenWorldQuietOnFixedUnderAnEdgeOrAPressThatStays) {
    for (const Pred held : {Pred::edge, Pred::touch}) {
        ChartRun r("fixed");
        r.tick({});
        r.hold(with({Pred::at_home}), 2); // out of home first
        r.hold(with({held}), 10);
        EXPECT_EQ(r.first("frozen-world"), nullptr) << pred_name(held) << ": " << r.first("frozen-world")->what;
    }
}

// Each per-tick assumption, on the first explored configuration (BFS order)
// from which one valuation breaks it and nothing else: replayed from the
// start, nothing fires until that tick, and then that monitor alone.
// timers-monotone needs a timer that elapsed without a row firing, which no
// configuration of fixed or paper has (each fires on its timer): it is shown
// from such a configuration, set with Monitors::restore.
TEST(BoundedMonitors, EachPerTickAssumptionFiresAloneAtTheTickThatBreaksIt) {
    const Params params;
    auto chart = make_chart("fixed");
    const verify::ChartFacts facts(chart->graph());
    const verify::Graph g = verify::explore(*chart, facts);
    const Monitors pristine(facts.g, params, spec::Bounds{}); // copied per try: its tables are made once
    for (const auto& a : spec::assumptions()) {
        if (!a.broken) continue;
        SCOPED_TRACE(a.name);
        bool shown = false;
        for (std::size_t n = 0; n < g.nodes.size() && !shown; ++n) {
            const auto& node = g.nodes[n];
            for (unsigned b = 0; b < verify::kValuations && !shown; ++b) {
                const Predicates v{static_cast<std::uint16_t>(b)};
                if (!a.broken(node.env, facts.phase(node.leaf), v)) continue;
                if (spec::first_broken(node.env, facts.phase(node.leaf), v) != &a) continue;
                verify::Trace t = verify::path_to(g, static_cast<int>(n));
                auto run = chart->clone();
                run->restart();
                Monitors m = pristine;
                std::vector<Violation> out;
                for (std::size_t i = 0; i < t.steps.size(); ++i) {
                    const int row = run->step(t.steps[i].v);
                    m.observe(static_cast<double>(i) * 1e-6, t.steps[i].v, row, run->active().leaf(), out);
                }
                if (!out.empty()) continue; // this path breaks something on the way: another one
                const int row = run->step(v);
                m.observe(static_cast<double>(t.steps.size()) * 1e-6, v, row, run->active().leaf(), out);
                if (out.size() != 1) continue; // the chart then breaks something more: another one
                EXPECT_EQ(m.list()[out[0].monitor].name, a.name);
                EXPECT_EQ(out[0].tick, static_cast<long>(t.steps.size()));
                shown = true;
            }
        }
        if (!shown && std::string(a.name) == "timers-monotone") {
            const int reverse = facts.g.find_state("Search/AvoidEdges/Reverse");
            ASSERT_GE(reverse, 0);
            spec::Env e;
            e.work_reset = e.fresh = false;
            e.elapsed = true; // reverse_done held on the last tick, and no row fired
            Monitors m(facts.g, params, spec::Bounds{});
            m.restore(reverse, e);
            std::vector<Violation> out;
            m.observe(0, Predicates{}, -1, reverse, out);
            ASSERT_EQ(out.size(), 1u);
            EXPECT_EQ(m.list()[out[0].monitor].name, a.name);
            EXPECT_NE(out[0].what.find("reverse_done went false again"), std::string::npos) << out[0].what;
            shown = true;
        }
        EXPECT_TRUE(shown) << "no world breaks " << a.name << " alone";
    }
}
