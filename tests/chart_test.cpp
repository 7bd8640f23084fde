// The ChartGraph read off the MSM tables, and the compiled charts stepped directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "statecharts/charts.hpp"
#include "verify/table_chart.hpp"

using namespace forager;

class EachChart : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, EachChart, ::testing::Values("paper", "fixed", "fixed-v2", "fixed-v1"));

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
    const bool reverses = GetParam() == "fixed" || GetParam() == "fixed-v2";
    const std::string back = reverses ? "/Reverse" : "/Backoff"; // change 22
    const std::string follow = GetParam() == "fixed" ? "/FarFollow" : "/EdgeFollow"; // change 25
    for (const std::string& p : {std::string("Search/Wander"), edge_avoid + back, edge_avoid + "/Turn",
                                 std::string("Grasp"), std::string("Return/Straight"), "Return" + follow,
                                 std::string("Release"), "ExitHome" + back, std::string("ExitHome/Turn"),
                                 std::string("Night/Rest"), "Night/Return" + follow,
                                 std::string("BatteryLow/Stopped")})
        EXPECT_GE(g.find_state(p), 0) << p;
    if (GetParam() != "paper") {
        EXPECT_GE(g.find_state("Search/AvoidObstacle" + back), 0);
    }
}

// The top-level tables as paper_chart.cpp and fixed_chart.cpp write them
// (source, target, guard as printed), in table order.
const std::vector<std::string>& top_table(const std::string& chart) {
    static const std::vector<std::string> paper = {
        "Search -> Grasp when obj && N3",
        "Search -> Night when work_over && N3",
        "Search -> BatteryLow when batt_low && N3",
        "Grasp -> Return when grip_done && N5",
        "Grasp -> BatteryLow when batt_low && N3",
        "Return -> Release when hive",
        "Return -> Search when !obj && N6",
        "Return -> BatteryLow when batt_low && N3",
        "Release -> ExitHome when grip_done && N7",
        "Release -> Night when grip_done && work_over && N3",
        "Release -> BatteryLow when batt_low && N3",
        "ExitHome -> ExitHome when touch && N7",
        "ExitHome -> Search when turn_done && N4",
        "ExitHome -> BatteryLow when batt_low && N3",
        "Night -> Search when rest_over && N4",
        "Night -> BatteryLow when batt_low && N3",
    };
    static const std::vector<std::string> fixed = {
        "Search -> Grasp when obj && N3 && !hive && !work_over && !batt_low",
        "Search -> Night when work_over && N3 && !batt_low",
        "Search -> BatteryLow when batt_low && N3",
        "Grasp -> Return when grip_done && obj && N5fix && !batt_low",
        "Grasp -> Reopen when grip_done && !obj && !batt_low",
        "Grasp -> BatteryLow when batt_low && N3",
        "Return -> Release when hive && !batt_low",
        "Return -> Reopen when !hive && N6fix",
        "Return -> BatteryLow when batt_low && N3",
        "Reopen -> Search when grip_done && !batt_low",
        "Reopen -> BatteryLow when batt_low && N3",
        "Release -> ExitHome when grip_done && N7fix && !batt_low",
        "Release -> Night when grip_done && work_over && N3 && !batt_low",
        "Release -> BatteryLow when batt_low && N3",
        "ExitHome -> Search when turn_done && N4fix",
        "ExitHome -> Night when turn_done && work_over && N3 && !batt_low",
        "ExitHome -> BatteryLow when batt_low && N3",
        "Night -> ExitHome when rest_over && !batt_low",
        "Night -> BatteryLow when batt_low && N3",
    };
    if (chart == "paper") return paper;
    if (chart != "fixed") return fixed;
    // Change 26: no grasp where dead reckoning puts the home zone.
    static const std::vector<std::string> zoned = [] {
        std::vector<std::string> rows = fixed;
        rows[0] = "Search -> Grasp when obj && N3 && !hive && !at_home && !work_over && !batt_low";
        return rows;
    }();
    return zoned;
}

TEST_P(EachChart, RowsComeFromTheTableWithTheirGuards) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    EXPECT_GT(g.rows.size(), 20u);
    std::vector<std::string> top;
    for (const auto& r : g.rows) {
        EXPECT_EQ(g.states[static_cast<std::size_t>(r.source)].parent, r.machine);
        EXPECT_EQ(g.states[static_cast<std::size_t>(r.target)].parent, r.machine);
        EXPECT_FALSE(r.guard.empty());
        ASSERT_FALSE(r.eval.empty());
        if (r.machine == 0) {
            EXPECT_EQ(r.position, static_cast<int>(top.size()));
            top.push_back(g.states[static_cast<std::size_t>(r.source)].name + " -> " +
                          g.states[static_cast<std::size_t>(r.target)].name + " when " + r.guard);
        }
    }
    EXPECT_EQ(top, top_table(GetParam()));
    std::set<std::string> named;
    for (const auto& n : g.named) named.insert(n.name);
    const std::vector<std::string> want =
        GetParam() == "paper" ? std::vector<std::string>{"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"}
                              : std::vector<std::string>{"N2", "N3", "N4fix", "N5fix", "N6fix", "N7", "N7fix", "N8fix"};
    EXPECT_EQ(std::vector<std::string>(named.begin(), named.end()), want);
}

namespace {
// The rows the graph says may fire now: in each active machine, those leaving
// its active child whose guard holds under v.
std::vector<int> enabled_rows(const ChartGraph& g, const ActivePath& a, Predicates v) {
    std::vector<int> out;
    int machine = 0;
    for (int d = 0; d < a.depth; ++d) {
        const int active = a.state[static_cast<std::size_t>(d)];
        for (int r : g.states[static_cast<std::size_t>(machine)].rows)
            if (g.rows[static_cast<std::size_t>(r)].source == active && g.rows[static_cast<std::size_t>(r)].eval(v))
                out.push_back(r);
        machine = active;
    }
    return out;
}
// The row MSM fires, as ChartGraph::tried_rows states its priority (the one the
// exports copy): the deepest active state's rows first, each in tried order.
// `tried` holds tried_rows of every state, read once per chart (this runs 2^16
// times per configuration).
int first_tried(const ChartGraph& g, const std::vector<std::vector<int>>& tried, const ActivePath& a, Predicates v) {
    for (int d = a.depth; d-- > 0;)
        for (int r : tried[static_cast<std::size_t>(a.state[static_cast<std::size_t>(d)])])
            if (g.rows[static_cast<std::size_t>(r)].eval(v)) return r;
    return -1;
}
std::vector<int> key(const ActivePath& a) {
    return std::vector<int>(a.state.begin(), a.state.begin() + a.depth);
}
} // namespace

// Every active configuration the Boost.MSM machine reaches, fed every
// valuation: what it does is what the graph's rows say, the row that fires is
// the one tried_rows' priority picks, every row is done, and the table
// interpreter `forager mutate` runs its mutants on (verify/table_chart.hpp)
// fires the same row into the same configuration.
TEST_P(EachChart, TheMachineDoesWhatTheGraphRowsSay) {
    for (const ExitMode exit : {ExitMode::BackoffTurn, ExitMode::EdgeFollow}) {
        const auto initial = make_chart(GetParam(), exit);
        const ChartGraph& g = initial->graph();
        std::vector<std::vector<int>> tried;
        for (std::size_t k = 0; k < g.states.size(); ++k) tried.push_back(k == 0 ? std::vector<int>{} : g.tried_rows(static_cast<int>(k)));
        std::vector<std::unique_ptr<Chart>> todo;
        std::set<std::vector<int>> seen{key(initial->active())};
        todo.push_back(initial->clone());
        std::set<int> fired;
        auto probe = initial->clone();
        verify::TableChart table(std::make_shared<const ChartGraph>(g));
        int mismatches = 0;
        while (!todo.empty() && mismatches < 10) {
            const std::unique_ptr<Chart> at = std::move(todo.back());
            todo.pop_back();
            const ActivePath before = at->active();
            for (unsigned bits = 0; bits < (1u << kPredCount); ++bits) {
                const Predicates v{static_cast<std::uint16_t>(bits)};
                probe->copy_from(*at);
                const int row = probe->step(v);
                const ActivePath after = probe->active();
                table.set_active(before);
                const int table_row = table.step(v);
                if (table_row != row || !(table.active() == after)) {
                    ++mismatches;
                    ADD_FAILURE() << at->active_path() << " under " << to_string(v) << ": the table interpreter fired row "
                                  << table_row << " into " << table.active_path() << ", the machine row " << row << " into "
                                  << probe->active_path();
                }
                const std::vector<int> enabled = enabled_rows(g, before, v);
                const std::string where = at->active_path() + " under " + to_string(v);
                if (row < 0) {
                    if (!enabled.empty() || !(after == before)) {
                        ++mismatches;
                        ADD_FAILURE() << where << ": no row fired, but the graph enables " << enabled.size()
                                      << " and the machine went to " << probe->active_path();
                    }
                    continue;
                }
                fired.insert(row);
                const RowInfo& r = g.rows[static_cast<std::size_t>(row)];
                const int depth = g.states[static_cast<std::size_t>(r.target)].depth;
                const bool lands = after.depth >= depth && after.state[static_cast<std::size_t>(depth - 1)] == r.target;
                if (std::find(enabled.begin(), enabled.end(), row) == enabled.end() || row != first_tried(g, tried, before, v) || !lands) {
                    ++mismatches;
                    ADD_FAILURE() << where << ": row " << row << " ("
                                  << g.states[static_cast<std::size_t>(r.source)].path << " -> "
                                  << g.states[static_cast<std::size_t>(r.target)].path << " when " << r.guard
                                  << ") fired, into " << probe->active_path();
                }
                if (seen.insert(key(after)).second) todo.push_back(probe->clone());
            }
        }
        EXPECT_EQ(fired.size(), g.rows.size()) << exit_mode_name(exit) << ": rows of the graph the machine never fires";
    }
}

TEST_P(EachChart, StepReportsTheRowThatFired) {
    auto chart = make_chart(GetParam());
    EXPECT_EQ(chart->active_path(), "Search/Wander");
    EXPECT_EQ(chart->step(Predicates{}), -1);
    const int row = chart->step(Predicates{}.set(Pred::edge));
    ASSERT_GE(row, 0);
    const auto& r = chart->graph().rows[static_cast<std::size_t>(row)];
    EXPECT_EQ(chart->graph().states[static_cast<std::size_t>(r.source)].path, "Search/Wander");
    const char* back = GetParam() == "fixed" || GetParam() == "fixed-v2" ? "/Reverse" : "/Backoff"; // change 22
    EXPECT_EQ(chart->active_path(), (GetParam() == "paper" ? "Search/Avoid" : "Search/AvoidEdges") + std::string(back));
    EXPECT_EQ(chart->active().depth, 3);
}

TEST_P(EachChart, ClonesAreIndependent) {
    auto a = make_chart(GetParam());
    auto b = a->clone();
    a->step(Predicates{}.set(Pred::batt_low));
    EXPECT_EQ(a->active_path(), GetParam() == "fixed" ? "BatteryLow/Return/Homing" : "BatteryLow/Return/Straight");
    EXPECT_EQ(b->active_path(), "Search/Wander");
    a->restart();
    EXPECT_EQ(a->active_path(), "Search/Wander");
}

TEST(Charts, UnknownNameIsRefusedWithTheKnownOnes) {
    try {
        make_chart("nope");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "unknown chart 'nope' (known: paper, fixed, fixed-v2, fixed-v1, safe-stop)");
    }
}
