#pragma once
// A trace written by `forager sim --trace` or by forager-ev3 on a brick (no
// pose) as a Recording for the replay page, with the rows the chart fired
// recomputed by feeding it the trace's predicates column.
#include <string>

#include "core/chart.hpp"
#include "sim/recording.hpp"

namespace forager::sim {

// Without an arena. Throws std::runtime_error naming file:line for a malformed
// row, and for the first row whose state the chart does not reach from the
// predicates (the trace is another chart's: `chart` is restarted first).
Recording recording_from_trace(const std::string& csv_path, Chart& chart);

// "obj touch" -> those bits; "-" -> none. Throws std::runtime_error naming an
// unknown predicate.
Predicates predicates_from_string(const std::string& names);

} // namespace forager::sim
