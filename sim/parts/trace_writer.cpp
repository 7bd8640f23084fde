#include "sim/parts/trace_writer.hpp"

#include "core/trace_csv.hpp"

namespace forager::sim {

TraceWriter::TraceWriter(const std::string& path, const Assurance& assurance) : assurance_(assurance) {
    if (path.empty()) return;
    file_ = AtomicFile(path, "trace");
    file_.out() << trace_csv_header();
}

void TraceWriter::on_tick(const Tick& tick, MissionResult&) {
    if (!file_.is_open()) return;
    const Pose& p = tick.pose;
    write_trace_row(file_.out(), {tick.t, TracePose{p.x, p.y, p.heading}, tick.readings, tick.controller.predicates(),
                                  tick.controller.state_path(), tick.command, assurance_.fired_now()});
    file_.check(); // now, while errno still tells why
}

void TraceWriter::on_end(MissionResult&) {
    if (!file_.is_open()) return;
    file_.commit();
}

} // namespace forager::sim
