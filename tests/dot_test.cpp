// The DOT drawing of each chart is accepted by Graphviz and names every state
// in its own node or cluster; a highlighted row colours that edge alone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "statecharts/charts.hpp"
#include "statecharts/dot.hpp"

using namespace forager;

namespace {
// How the drawing names a state: a leaf is node sN; a composite is its
// cluster_N, reached through its initial point init_N.
std::string node_of(const ChartGraph& g, int s) {
    return (g.states[static_cast<std::size_t>(s)].composite ? "init_" : "s") + std::to_string(s);
}
// The SVG group (node, cluster or edge) whose <title> is `title`; "" if none.
std::string svg_group(const std::string& svg, const std::string& title) {
    const std::size_t at = svg.find("<title>" + title + "</title>");
    if (at == std::string::npos) return "";
    return svg.substr(at, svg.find("</g>", at) - at);
}
// The DOT lines that draw transition rows, in row order (the initial-state
// arrows carry no label).
std::vector<std::string> row_lines(const std::string& dot) {
    std::vector<std::string> rows;
    std::istringstream in(dot);
    for (std::string line; std::getline(in, line);)
        if (line.find(" -> ") != std::string::npos && line.find("[label=") != std::string::npos) rows.push_back(line);
    return rows;
}
std::string render_svg(const std::string& dot_text, const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("forager_dot_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto dot = dir / "chart.dot";
    const auto svg = dir / "chart.svg";
    std::ofstream(dot) << dot_text;
    const std::string cmd = "dot -Tsvg '" + dot.string() + "' -o '" + svg.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::stringstream text;
    text << std::ifstream(svg).rdbuf();
    std::filesystem::remove_all(dir);
    return text.str();
}
} // namespace

class DotOf : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, DotOf, ::testing::Values("paper", "fixed"));

TEST_P(DotOf, GraphvizRendersItWithEveryState) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    const std::string s = render_svg(to_dot(g), GetParam());
    ASSERT_FALSE(s.empty());
    // Each state by its own node or cluster: six states are called Backoff.
    for (std::size_t i = 1; i < g.states.size(); ++i) {
        const int id = static_cast<int>(i);
        const std::string title = g.states[i].composite ? "cluster_" + std::to_string(id) : node_of(g, id);
        const std::string group = svg_group(s, title);
        ASSERT_FALSE(group.empty()) << g.states[i].path << ": no " << title;
        EXPECT_NE(group.find(">" + g.states[i].name + "</text>"), std::string::npos) << g.states[i].path << " in " << title;
    }
    for (const auto& n : g.named) EXPECT_NE(s.find(n.name + " = "), std::string::npos) << n.name;
}

TEST_P(DotOf, HighlightColoursTheGivenRowAlone) {
    const auto chart = make_chart(GetParam());
    const ChartGraph& g = chart->graph();
    for (const std::string& line : row_lines(to_dot(g))) EXPECT_EQ(line.find("red"), std::string::npos) << line;
    ASSERT_EQ(row_lines(to_dot(g)).size(), g.rows.size());
    for (std::size_t i = 0; i < g.rows.size(); ++i) {
        DotStyle style;
        style.highlight_rows = {static_cast<int>(i)};
        const std::vector<std::string> lines = row_lines(to_dot(g, style));
        ASSERT_EQ(lines.size(), g.rows.size());
        const auto& r = g.rows[i];
        const std::string want = "  " + node_of(g, r.source) + " -> " + node_of(g, r.target) + " [label=\"" + r.guard + "\"";
        for (std::size_t k = 0; k < lines.size(); ++k) {
            const bool red = lines[k].find("color=red") != std::string::npos;
            EXPECT_EQ(red, k == i) << "row " << i << " highlighted, line " << k << ": " << lines[k];
        }
        EXPECT_EQ(lines[i].compare(0, want.size(), want), 0) << lines[i] << "\nwant " << want;
    }
}

TEST(Dot, HighlightedEdgeIsTheOnlyRedOneInTheDrawing) {
    // paper's Return/Straight -> Return/EdgeFollow: leaf to leaf, one edge in the SVG.
    const auto chart = make_chart("paper");
    const ChartGraph& g = chart->graph();
    const int from = g.find_state("Return/Straight"), to = g.find_state("Return/EdgeFollow");
    DotStyle style;
    for (std::size_t i = 0; i < g.rows.size(); ++i)
        if (g.rows[i].source == from && g.rows[i].target == to) style.highlight_rows.push_back(static_cast<int>(i));
    ASSERT_EQ(style.highlight_rows.size(), 1u);
    const std::string s = render_svg(to_dot(g, style), "highlight");
    const std::string edge = svg_group(s, node_of(g, from) + "&#45;&gt;" + node_of(g, to));
    ASSERT_FALSE(edge.empty());
    EXPECT_NE(edge.find("stroke=\"red\""), std::string::npos) << edge;
    std::size_t red_edges = 0;
    for (std::size_t at = s.find("class=\"edge\""); at != std::string::npos; at = s.find("class=\"edge\"", at + 1))
        red_edges += s.substr(at, s.find("</g>", at) - at).find("stroke=\"red\"") != std::string::npos ? 1 : 0;
    EXPECT_EQ(red_edges, 1u);
}
