// A physical run's predicates replayed through the checker's model: chart-logic
// when the run does what one of the checker's counterexamples does, assumption
// when the world broke one of the checker's assumptions, physical otherwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "statecharts/charts.hpp"
#include "verify/abstract_run.hpp"
#include "verify/trace.hpp"

using namespace forager;
using verify::FailureClass;

namespace {

// The models are built once: each explores and checks its chart.
const verify::AbstractModel& model(const std::string& name) {
    static const auto paper = std::make_unique<verify::AbstractModel>(*make_chart("paper"));
    static const auto fixed = std::make_unique<verify::AbstractModel>(*make_chart("fixed"));
    return name == "paper" ? *paper : *fixed;
}

const verify::CheckResult& result(const verify::Report& r, const std::string& check) {
    for (const auto& c : r.checks)
        if (c.name == check) return c;
    throw std::runtime_error("no check " + check);
}

// The trace's valuations, its cycle fed `repeats` times after the prefix.
std::vector<Predicates> valuations(const verify::Trace& t, int repeats) {
    std::vector<Predicates> out;
    const std::size_t start = t.cycle_start < 0 ? t.steps.size() : static_cast<std::size_t>(t.cycle_start);
    for (std::size_t i = 0; i < start; ++i) out.push_back(t.steps[i].v);
    for (int k = 0; k < repeats; ++k)
        for (std::size_t i = start; i < t.steps.size(); ++i) out.push_back(t.steps[i].v);
    return out;
}

bool same(const verify::Trace& a, const verify::Trace& b) {
    if (a.cycle_start != b.cycle_start || a.steps.size() != b.steps.size()) return false;
    for (std::size_t i = 0; i < a.steps.size(); ++i)
        if (a.steps[i].v != b.steps[i].v || a.steps[i].row != b.steps[i].row || a.steps[i].leaf != b.steps[i].leaf) return false;
    return true;
}

Predicates with(std::initializer_list<Pred> preds) {
    Predicates v;
    for (Pred p : preds) v.set(p);
    return v;
}

} // namespace

TEST(AbstractRun, EveryCheckIsShownByAPropertyThatItExplains) {
    const std::set<std::string> unshown = {"unreachable", "conflict", "inv.rest-at-home"};
    const auto& props = verify::physical_properties();
    for (const std::string chart : {"paper", "fixed"}) {
        ASSERT_EQ(model(chart).report().checks.size(), 11u);
        for (const auto& c : model(chart).report().checks) {
            const std::string p = verify::property_showing(c.name);
            if (unshown.count(c.name)) {
                EXPECT_EQ(p, "") << c.name;
                continue;
            }
            ASSERT_NE(std::find(props.begin(), props.end(), p), props.end()) << c.name << " -> '" << p << "'";
            const auto& explained = verify::checks_explaining(p);
            EXPECT_NE(std::find(explained.begin(), explained.end(), c.name), explained.end()) << c.name << " -> " << p;
        }
    }
    // And every check a property names is one the checker runs.
    for (const auto& p : props)
        for (const auto& c : verify::checks_explaining(p)) EXPECT_NO_THROW(result(model("paper").report(), c)) << p;
    EXPECT_THROW(verify::checks_explaining("nope"), std::invalid_argument);
}

TEST(AbstractRun, PapersLivelocksReplayedAreChartLogic) {
    const auto& m = model("paper");
    const auto& livelocks = result(m.report(), "livelock").findings;
    ASSERT_EQ(livelocks.size(), 2u);
    for (const auto& f : livelocks) {
        const auto ticks = valuations(f.trace, 200);
        const std::size_t cycle = f.trace.steps.size() - static_cast<std::size_t>(f.trace.cycle_start);
        const auto v = m.classify(ticks, ticks.size() - 1, 100 * cycle, "no-stuck");
        EXPECT_EQ(v.cls, FailureClass::ChartLogic) << v.summary;
        EXPECT_EQ(v.check, "livelock") << v.summary;
        EXPECT_TRUE(same(v.counterexample, f.trace)) << f.summary << "\n vs: " << v.summary;
        EXPECT_EQ(v.tick, f.trace.cycle_start) << v.summary;
        auto chart = make_chart("paper");
        EXPECT_EQ(verify::replay(v.counterexample, *chart), "");
    }
}

TEST(AbstractRun, AWindowThatReachesBackPastTheTrapIsNotTheTrap) {
    // The home-area trap's prefix delivers an object (progress): a window that
    // includes the delivery was not trapped all along.
    const auto& f = result(model("paper").report(), "livelock").findings.at(1);
    const auto ticks = valuations(f.trace, 20);
    const auto v = model("paper").classify(ticks, ticks.size() - 1, ticks.size(), "no-stuck");
    EXPECT_EQ(v.cls, FailureClass::Physical) << v.summary;
    EXPECT_EQ(v.check, "");
    EXPECT_TRUE(v.counterexample.steps.empty());
}

TEST(AbstractRun, TheSameSequenceOnFixedIsNotChartLogic) {
    for (const auto& f : result(model("paper").report(), "livelock").findings) {
        const auto ticks = valuations(f.trace, 200);
        const auto v = model("fixed").classify(ticks, ticks.size() - 1, 100, "no-stuck");
        EXPECT_NE(v.cls, FailureClass::ChartLogic) << v.summary;
        EXPECT_TRUE(v.counterexample.steps.empty());
    }
}

TEST(AbstractRun, PapersInvariantFindingsReplayedAreChartLogic) {
    const auto& m = model("paper");
    int tried = 0;
    for (const auto& c : m.report().checks) {
        if (c.name.rfind("inv.", 0) != 0 || verify::property_showing(c.name).empty()) continue;
        for (const auto& f : c.findings) {
            const auto ticks = valuations(f.trace, 0);
            const auto v = m.classify(ticks, ticks.size() - 1, 5, verify::property_showing(c.name));
            EXPECT_EQ(v.cls, FailureClass::ChartLogic) << f.summary << ": " << v.summary;
            EXPECT_EQ(v.check, c.name) << f.summary << ": " << v.summary;
            EXPECT_TRUE(same(v.counterexample, f.trace)) << f.summary;
            EXPECT_EQ(v.tick, static_cast<long>(ticks.size() - 1));
            ++tried;
        }
    }
    EXPECT_EQ(tried, 6); // battery-heads-home (5), no-backoff-restart-by-edge (1)
}

TEST(AbstractRun, AnInvariantBrokenBeforeTheWindowDoesNotExplainTheFailure) {
    // paper backs off again because of an edge on tick 1, then sees nothing for 100 ticks.
    const auto& f = result(model("paper").report(), "inv.no-backoff-restart-by-edge").findings.at(0);
    auto ticks = valuations(f.trace, 0);
    ticks.resize(ticks.size() + 100, Predicates{});
    const auto v = model("paper").classify(ticks, ticks.size() - 1, 10, "inside");
    EXPECT_EQ(v.cls, FailureClass::Physical) << v.summary;
}

TEST(AbstractRun, ATimerOutsideItsPhaseIsAnAssumption) {
    std::vector<Predicates> ticks(30, Predicates{});
    ticks[20] = with({Pred::backoff_done}); // Search/Wander has no backoff timer
    for (const std::string chart : {"paper", "fixed"}) {
        const auto v = model(chart).classify(ticks, 25, 10, "inside");
        EXPECT_EQ(v.cls, FailureClass::Assumption) << v.summary;
        EXPECT_EQ(v.check, "timers-own-phase");
        EXPECT_EQ(v.tick, 20);
        EXPECT_NE(v.summary.find("backoff_done held in Search/Wander"), std::string::npos) << v.summary;
        // Outside the window it is not the failure's cause, but it is mentioned.
        const auto later = model(chart).classify(ticks, 29, 5, "inside");
        EXPECT_EQ(later.cls, FailureClass::Physical) << later.summary;
        EXPECT_NE(later.summary.find("at tick 20, the world broke timers-own-phase"), std::string::npos) << later.summary;
    }
}

TEST(AbstractRun, EachPerTickAssumptionIsNamed) {
    verify::Env e;
    EXPECT_EQ(verify::broken_assumption(e, Phase::Wander, Predicates{}), "");
    EXPECT_EQ(verify::broken_assumption(e, Phase::Wander, with({Pred::hive})), "hive-is-near");
    EXPECT_EQ(verify::broken_assumption(e, Phase::Wander, with({Pred::work_over})), "work-until-rest");
    EXPECT_EQ(verify::broken_assumption(e, Phase::Wander, with({Pred::turn_done})), "timers-own-phase");
    EXPECT_EQ(verify::broken_assumption(e, Phase::Turn, with({Pred::turn_done})), "timers-start-false");
    e.work_reset = false;
    e.fresh = false;
    EXPECT_EQ(verify::broken_assumption(e, Phase::Turn, with({Pred::turn_done})), "");
    e.elapsed = true;
    EXPECT_EQ(verify::broken_assumption(e, Phase::Turn, Predicates{}), "timers-monotone");
    e.batt = true;
    EXPECT_EQ(verify::broken_assumption(e, Phase::Turn, with({Pred::turn_done})), "battery-latched");
    e.batt = false;
    e.work = true;
    EXPECT_EQ(verify::broken_assumption(e, Phase::Turn, with({Pred::turn_done})), "work-until-rest");
}

TEST(AbstractRun, AQuietRunIsPhysical) {
    const std::vector<Predicates> ticks(500, Predicates{});
    for (const std::string chart : {"paper", "fixed"})
        for (const auto& p : verify::physical_properties()) {
            const auto v = model(chart).classify(ticks, 499, 400, p);
            EXPECT_EQ(v.cls, FailureClass::Physical) << chart << " " << p << ": " << v.summary;
            EXPECT_EQ(v.summary, "the chart did what was checked: every step admissible, no check broken: geometry, sensing or "
                                 "strategy");
            EXPECT_EQ(v.tick, -1);
        }
    EXPECT_THROW(model("fixed").classify(ticks, 500, 10, "inside"), std::invalid_argument);
    EXPECT_THROW(model("fixed").classify(ticks, 10, 10, "nope"), std::invalid_argument);
}

TEST(AbstractRun, PapersGraspDeadlockIsChartLogicForAStuckRobot) {
    const auto& f = result(model("paper").report(), "deadlock").findings.at(0);
    const auto ticks = valuations(f.trace, 300);
    const auto v = verify::classify_run(*make_chart("paper"), ticks, ticks.size() - 1, 250, "no-stuck");
    EXPECT_EQ(v.cls, FailureClass::ChartLogic) << v.summary;
    EXPECT_EQ(v.check, "deadlock");
    EXPECT_TRUE(same(v.counterexample, f.trace));
}

TEST(AbstractRun, ABumpLoopThatTheCheckerDoesNotReportIsPhysical) {
    // The robot bumps into something, backs off, turns, wanders into it again,
    // every maneuver completing (its timer elapses after 3 ticks): a loop of
    // rows without progress, but no cycle the checker reports (a completed
    // maneuver changes what is sensed: frozen-world), so the loop is physical.
    for (const std::string name : {"paper", "fixed"}) {
        auto chart = make_chart(name);
        const ChartGraph& g = chart->graph();
        std::vector<Predicates> ticks;
        std::set<int> rows;
        int leaf = chart->active().leaf(), since = 0;
        for (int t = 0; t < 600; ++t) {
            const Phase ph = g.states[static_cast<std::size_t>(leaf)].phase;
            Predicates v;
            if (ph == Phase::Wander) v.set(Pred::touch);
            if (const auto timer = timer_of(ph); timer && since >= 3) v.set(*timer);
            ticks.push_back(v);
            const int row = chart->step(v);
            if (row >= 0) rows.insert(row);
            since = row >= 0 ? 0 : since + 1;
            leaf = chart->active().leaf();
        }
        ASSERT_GE(rows.size(), 3u) << name << ": the loop fires its rows";
        const auto v = model(name).classify(ticks, 599, 300, "no-stuck");
        EXPECT_EQ(v.cls, FailureClass::Physical) << name << ": " << v.summary;
        EXPECT_EQ(v.summary.rfind("the chart did what was checked", 0), 0u) << v.summary;
    }
}

namespace {
// A chart written by hand, two leaves: Wander -> Release on `guard` (a release
// anywhere: inv.release-at-hive breaks whenever it fires with the object seen),
// Release -> Wander on grip_done.
class TinyChart : public Chart {
public:
    TinyChart(bool (*guard)(Predicates), const std::string& text) : g_(std::make_shared<ChartGraph>()) {
        g_->name = "tiny";
        StateInfo root{"tiny", "", -1, 0, true, 1, {1, 2}, {0, 1}, Phase::Wander, AdvancedBehavior::Search, false, false};
        StateInfo wander{"Wander", "Wander", 0, 1, false, -1, {}, {}, Phase::Wander, AdvancedBehavior::Search, false, false};
        StateInfo release{"Release", "Release", 0, 1, false, -1, {}, {}, Phase::Release, AdvancedBehavior::ReturnToHive, false, true};
        g_->states = {root, wander, release};
        RowInfo out{0, 0, 1, 2, "", text, text, 0, guard};
        RowInfo back{0, 1, 2, 1, "", "grip_done", "grip_done", bit(Pred::grip_done), +[](Predicates p) { return p[Pred::grip_done]; }};
        g_->rows = {out, back};
    }
    const ChartGraph& graph() const override { return *g_; }
    std::unique_ptr<Chart> clone() const override { return std::make_unique<TinyChart>(*this); }
    void copy_from(const Chart& other) override { leaf_ = static_cast<const TinyChart&>(other).leaf_; }
    void restart() override { leaf_ = 1; }
    int step(Predicates p) override {
        for (std::size_t r = 0; r < g_->rows.size(); ++r)
            if (g_->rows[r].source == leaf_ && g_->rows[r].eval(p)) {
                leaf_ = g_->rows[r].target;
                return static_cast<int>(r);
            }
        return -1;
    }
    ActivePath active() const override {
        ActivePath a;
        a.depth = 1;
        a.state[0] = static_cast<std::int16_t>(leaf_);
        return a;
    }

private:
    std::shared_ptr<ChartGraph> g_;
    int leaf_ = 1;
};
} // namespace

TEST(AbstractRun, AnInvariantBrokenOnlyOffTheModelIsTheWorldsAssumption) {
    // The release fires only on turn_done, a timer Wander never runs: no admissible run releases.
    const TinyChart chart([](Predicates p) { return p[Pred::obj] && p[Pred::turn_done]; }, "obj && turn_done");
    const verify::AbstractModel m(chart);
    EXPECT_TRUE(result(m.report(), "inv.release-at-hive").holds());
    const std::vector<Predicates> ticks = {Predicates{}, with({Pred::obj, Pred::turn_done}), Predicates{}};
    const auto v = m.classify(ticks, 2, 5, "released-at-home");
    EXPECT_EQ(v.cls, FailureClass::Assumption) << v.summary;
    EXPECT_EQ(v.check, "timers-own-phase");
    EXPECT_EQ(v.tick, 1);
    EXPECT_NE(v.summary.find("the chart then broke inv.release-at-hive at tick 1"), std::string::npos) << v.summary;
    EXPECT_TRUE(v.counterexample.steps.empty());
}

TEST(AbstractRun, AnInvariantBrokenOffTheModelAsTheCheckerSawItIsChartLogic) {
    // The release fires on obj alone: the checker finds it; a run that also
    // sets a stray timer breaks the same invariant by the same row.
    const TinyChart chart([](Predicates p) { return p[Pred::obj]; }, "obj");
    const verify::AbstractModel m(chart);
    const auto& finding = result(m.report(), "inv.release-at-hive").findings.at(0);
    const auto on = m.classify({Predicates{}, with({Pred::obj})}, 1, 5, "released-at-home");
    EXPECT_EQ(on.cls, FailureClass::ChartLogic) << on.summary;
    EXPECT_EQ(on.check, "inv.release-at-hive");
    ASSERT_EQ(on.counterexample.steps.size(), 2u); // the run's own path: a wait, then the release
    const auto off = m.classify({Predicates{}, with({Pred::obj, Pred::turn_done})}, 1, 5, "released-at-home");
    EXPECT_EQ(off.cls, FailureClass::ChartLogic) << off.summary;
    EXPECT_EQ(off.check, "inv.release-at-hive");
    EXPECT_TRUE(same(off.counterexample, finding.trace));
    EXPECT_NE(off.summary.find("off the checker's model (the world broke timers-own-phase at tick 1"), std::string::npos)
        << off.summary;
    // On paper: an edge restarts the backoff whatever stray timer holds with it.
    const auto& restart = result(model("paper").report(), "inv.no-backoff-restart-by-edge").findings.at(0);
    const auto v = model("paper").classify({with({Pred::edge}), with({Pred::edge, Pred::rest_over})}, 1, 5, "inside");
    EXPECT_EQ(v.cls, FailureClass::ChartLogic) << v.summary;
    EXPECT_TRUE(same(v.counterexample, restart.trace));
}
