#pragma once
// The properties falsify searches a violation of: the simulator's mission
// monitors (sim::property_names(): inside, no-loss, ...) by their margins,
// and cover:ROW, "row ROW of the chart never fires", which a mission violates
// by firing it (coverage as a property, so one search serves both).
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "sim/mission.hpp"

namespace forager::falsify {

struct Property {
    std::string name; // as given: "inside", "cover:12"
    int row = -1;     // cover: the row (index into ChartGraph::rows); -1 for a monitor's property
};

// "inside,no-stuck" or "cover:12"; throws std::invalid_argument naming an
// unknown property or a row the chart does not have.
std::vector<Property> parse_properties(const std::string& list, const ChartGraph& g);

// The property's margin in this mission (< 0: violated). cover:ROW is -1 once
// the row fired; before, 1 / (1 + the entries into the row's source state),
// so a search prefers worlds that reach where the row starts.
double property_margin(const Property& p, const sim::MissionResult& r, const ChartGraph& g);

// When and where it was violated (the monitor's minimum; cover: the end of the mission).
sim::Margin property_detail(const Property& p, const sim::MissionResult& r, const ChartGraph& g);

} // namespace forager::falsify
