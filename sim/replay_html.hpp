#pragma once
// One self-contained HTML page (no network, no external script or font) that
// replays a recording: the arena and robot (when the recording has poses), the
// chart drawn by Graphviz with the active state path and the row that fired
// highlighted, that row's negotiator and guard, a timeline of top-level states
// with the events, plots of the readings with Params' thresholds, and the
// predicates; play/pause, speed, one tick back or on (buttons, space, arrows).
// `#t=SECONDS` in the address opens it at that time. The script and style are
// sim/replay_page.js and .css, embedded at build time.
#include <string>

#include "core/chart.hpp"
#include "core/params.hpp"
#include "sim/recording.hpp"

namespace forager::sim {

// `chart` is the chart the recording ran, `chart_svg` its drawing
// (sim/chart_svg.hpp), `params` the thresholds drawn on the plots. The same
// inputs give the same bytes. Throws std::runtime_error for a recorded state
// the chart has not.
std::string replay_html(const Recording& rec, const ChartGraph& chart, const std::string& chart_svg, const Params& params);

} // namespace forager::sim
