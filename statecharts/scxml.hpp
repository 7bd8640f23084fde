#pragma once
// W3C SCXML of a chart, generated from its ChartGraph: the state tree with its
// initial states, one `tick` event whose data carries the predicates, each row
// a <transition> whose cond is its guard, ordered so that SCXML's selection
// picks the row Boost.MSM fires (docs/export.md).
#include <string>

#include "core/chart.hpp"

namespace forager {

// `title` names the chart in the file's header comment ("paper, --exit-home backoff-turn").
std::string to_scxml(const ChartGraph& g, const std::string& title);

// The SCXML id of a state: its path with '.' for '/' ("Night.Return.Straight").
std::string scxml_id(const StateInfo& s);

} // namespace forager
