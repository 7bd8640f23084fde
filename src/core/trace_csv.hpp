#pragma once
// The per-tick trace, one CSV row per control tick. The simulator and
// forager-ev3 both write it and the replay reads it, so the format lives here
// once. A real brick knows no pose: its x, y and heading fields are empty.
#include <optional>
#include <ostream>
#include <string>

#include "core/predicates.hpp"
#include "core/readings.hpp"

namespace forager {

struct TracePose {
    double x = 0, y = 0, heading = 0; // decimetres, radians
};

struct TraceRow {
    double t = 0;
    std::optional<TracePose> pose;
    Readings readings;
    Predicates predicates;
    std::string state; // active state path, e.g. "Search/AvoidEdges/Backoff"
    MotorCommand command;
    std::string monitors; // the run-time monitors that fired on this tick, space-separated; "fallback" when the
                          // robot switched to it (docs/assurance.md); "" for none
};

// The header line, with its newline.
const char* trace_csv_header();
// The header before the monitors column (traces of forager-ev3 before it),
// which the replay still reads.
const char* trace_csv_header_without_monitors();
// Writes one row, with its newline.
void write_trace_row(std::ostream& out, const TraceRow& row);

} // namespace forager
