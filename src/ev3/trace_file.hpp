#pragma once
// The run's trace in the simulator's format (core/trace_csv.hpp), pose left
// empty. It is written to FILE.tmp and renamed to FILE when the run ends,
// however it ends (duration, signal, fault): every row is whole, and the rows
// up to a fault are what the viewer should replay.
#include <string>

#include "core/atomic_file.hpp"
#include "core/trace_csv.hpp"

namespace forager::ev3 {

struct TraceFile {
    AtomicFile file; // FILE.tmp until finish_trace; not open without a trace, or once it failed
    bool active() const { return file.is_open(); }
};

// Creates FILE.tmp with the header. Throws std::runtime_error naming FILE.
void open_trace(TraceFile& t, const std::string& path);
// Throws std::runtime_error naming FILE if the row cannot be written (and
// removes FILE.tmp: the trace is no longer active).
void append_trace(TraceFile& t, const TraceRow& row);
// Closes FILE.tmp and renames it to FILE. Throws std::runtime_error naming
// FILE (and removes FILE.tmp) if that fails.
void finish_trace(TraceFile& t);
// Removes FILE.tmp; never throws.
void discard_trace(TraceFile& t) noexcept;

} // namespace forager::ev3
