#pragma once
// One candidate world run as `forager sim --scenario` runs it: the scenario
// text is parsed exactly as the file will be, so what falsify measured is what
// the written file replays, bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "falsify/property.hpp"
#include "sim/mission.hpp"
#include "sim/scenario.hpp"

namespace forager::falsify {

// What every mission of a falsify run shares.
struct RunSettings {
    std::string chart;                // the chart under test
    std::vector<Property> properties; // searched for a violation, in this order
    const ChartGraph* graph = nullptr; // the chart's graph (cover:ROW)
};

// A point of the search: its coordinates, its noise seed and the scenario it makes.
struct Candidate {
    std::vector<double> values; // one per space dimension, in the dimension's units
    std::uint64_t seed = 0;     // noise, wandering and random layout
    std::string text;           // the scenario file's text
};

struct Outcome {
    bool valid = true;       // false: the point is no world (e.g. the objects do not fit); `error` says why
    std::string error;       // the scenario reader's message for an invalid point
    double score = 0;        // the least margin over the properties (< 0: one is violated)
    int violated = -1;       // index into RunSettings::properties of the first violated one, -1 if none
    sim::MissionResult result; // the mission, margins and all
};

// The mission options `forager sim --scenario FILE --chart C` uses for `sc`.
sim::MissionOptions mission_options(const sim::Scenario& sc, const std::string& chart);

// Parses `text` (named `name` in messages) and runs its mission. `extra` adds
// outputs (trace, recording, predicates), which change nothing in the run.
Outcome evaluate(const std::string& text, const std::string& name, const RunSettings& rs,
                 const sim::MissionOptions* extra = nullptr);

// Whether property `index` still fails in `o` (shrinking keeps what does).
inline bool fails(const Outcome& o, const RunSettings& rs, int index) {
    return o.valid && property_margin(rs.properties[static_cast<std::size_t>(index)], o.result, *rs.graph) < 0;
}

} // namespace forager::falsify
