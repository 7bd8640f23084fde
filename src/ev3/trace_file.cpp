#include "ev3/trace_file.hpp"

namespace forager::ev3 {

void open_trace(TraceFile& t, const std::string& path) {
    t.file = AtomicFile(path, "trace");
    t.file.out() << trace_csv_header();
    t.file.check();
}

void append_trace(TraceFile& t, const TraceRow& row) {
    write_trace_row(t.file.out(), row);
    t.file.check();
}

void finish_trace(TraceFile& t) { t.file.commit(); }

void discard_trace(TraceFile& t) noexcept { t.file.discard(); }

} // namespace forager::ev3
