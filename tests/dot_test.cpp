// The DOT drawing of each chart is accepted by Graphviz and names every state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "statecharts/charts.hpp"
#include "statecharts/dot.hpp"

using namespace forager;

class DotOf : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, DotOf, ::testing::Values("paper", "fixed"));

TEST_P(DotOf, GraphvizRendersItWithEveryState) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    const auto dir = std::filesystem::temp_directory_path() / ("forager_dot_" + GetParam() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto dot = dir / "chart.dot";
    const auto svg = dir / "chart.svg";
    std::ofstream(dot) << to_dot(g);
    const std::string cmd = "dot -Tsvg '" + dot.string() + "' -o '" + svg.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::stringstream text;
    text << std::ifstream(svg).rdbuf();
    const std::string s = text.str();
    for (std::size_t i = 1; i < g.states.size(); ++i)
        EXPECT_NE(s.find(">" + g.states[i].name + "</text>"), std::string::npos) << g.states[i].path;
    for (const auto& n : g.named) EXPECT_NE(s.find(n.name + " = "), std::string::npos) << n.name;
    std::filesystem::remove_all(dir);
}

TEST(Dot, HighlightColoursTheGivenRows) {
    const auto chart = make_chart("paper");
    DotStyle style;
    style.highlight_rows = {0};
    const std::string d = to_dot(chart->graph(), style);
    EXPECT_NE(d.find("color=red"), std::string::npos);
    EXPECT_EQ(to_dot(chart->graph()).find("color=red"), std::string::npos);
}
