// The ChartGraph read off the MSM tables, and the compiled charts stepped directly.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "statecharts/charts.hpp"

using namespace forager;

class EachChart : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, EachChart, ::testing::Values("paper", "fixed"));

TEST_P(EachChart, GraphIsATreeWithUniquePaths) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    std::set<std::string> paths;
    for (std::size_t i = 1; i < g.states.size(); ++i) {
        const auto& s = g.states[i];
        EXPECT_TRUE(paths.insert(s.path).second) << s.path;
        ASSERT_GE(s.parent, 0);
        EXPECT_TRUE(g.states[static_cast<std::size_t>(s.parent)].composite);
        if (s.composite) {
            EXPECT_GE(s.initial_child, 0) << s.path;
        }
    }
    const std::string edge_avoid = GetParam() == "paper" ? "Search/Avoid" : "Search/AvoidEdges";
    for (const std::string& p : {std::string("Search/Wander"), edge_avoid + "/Backoff", edge_avoid + "/Turn",
                                 std::string("Grasp"), std::string("Return/Straight"), std::string("Return/EdgeFollow"),
                                 std::string("Release"), std::string("ExitHome/Backoff"), std::string("ExitHome/Turn"),
                                 std::string("Night/Rest"), std::string("Night/Return/EdgeFollow"),
                                 std::string("BatteryLow/Stopped")})
        EXPECT_GE(g.find_state(p), 0) << p;
    if (GetParam() == "fixed") {
        EXPECT_GE(g.find_state("Search/AvoidObstacle/Backoff"), 0);
    }
}

TEST_P(EachChart, RowsComeFromTheTableWithTheirGuards) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    EXPECT_GT(g.rows.size(), 20u);
    for (const auto& r : g.rows) {
        EXPECT_EQ(g.states[static_cast<std::size_t>(r.source)].parent, r.machine);
        EXPECT_EQ(g.states[static_cast<std::size_t>(r.target)].parent, r.machine);
        EXPECT_FALSE(r.guard.empty());
        ASSERT_NE(r.eval, nullptr);
    }
    std::set<std::string> named;
    for (const auto& n : g.named) named.insert(n.name);
    const std::vector<std::string> want =
        GetParam() == "paper" ? std::vector<std::string>{"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"}
                              : std::vector<std::string>{"N2", "N3", "N4fix", "N5fix", "N6fix", "N7", "N7fix", "N8fix"};
    EXPECT_EQ(std::vector<std::string>(named.begin(), named.end()), want);
}

TEST_P(EachChart, StepReportsTheRowThatFired) {
    auto chart = make_chart(GetParam());
    EXPECT_EQ(chart->active_path(), "Search/Wander");
    EXPECT_EQ(chart->step(Predicates{}), -1);
    const int row = chart->step(Predicates{}.set(Pred::edge));
    ASSERT_GE(row, 0);
    const auto& r = chart->graph().rows[static_cast<std::size_t>(row)];
    EXPECT_EQ(chart->graph().states[static_cast<std::size_t>(r.source)].path, "Search/Wander");
    EXPECT_EQ(chart->active_path(), (GetParam() == "paper" ? "Search/Avoid" : "Search/AvoidEdges") + std::string("/Backoff"));
    EXPECT_EQ(chart->active().depth, 3);
}

TEST_P(EachChart, ClonesAreIndependent) {
    auto a = make_chart(GetParam());
    auto b = a->clone();
    a->step(Predicates{}.set(Pred::batt_low));
    EXPECT_EQ(a->active_path(), "BatteryLow/Return/Straight");
    EXPECT_EQ(b->active_path(), "Search/Wander");
    a->restart();
    EXPECT_EQ(a->active_path(), "Search/Wander");
}

TEST(Charts, UnknownNameIsRefusedWithTheKnownOnes) {
    try {
        make_chart("nope");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "unknown chart 'nope' (known: paper, fixed)");
    }
}
