#pragma once
// The chart as `forager dot` draws it, laid out by Graphviz (`dot -Tsvg`) with
// an id on every state, cluster and row (DotStyle::ids): the replay page's
// chart, which its script highlights by those ids.
#include <string>

#include "core/chart.hpp"

namespace forager::sim {

// The <svg> element alone (no XML prolog, comments or tooltips). Throws
// std::runtime_error, in one line, when Graphviz's dot is missing or fails.
std::string chart_svg(const ChartGraph& g);

} // namespace forager::sim
