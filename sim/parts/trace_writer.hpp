#pragma once
// The mission's CSV trace (MissionOptions::trace_csv, core/trace_csv.hpp): one
// row per control tick, written whole or not at all (core/atomic_file.hpp).
#include <string>

#include "core/atomic_file.hpp"
#include "sim/parts/assurance.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

class TraceWriter : public MissionPart {
public:
    // Throws std::runtime_error naming the file if it cannot be written.
    // `assurance`: the run-time monitors, whose tick runs before this one's.
    TraceWriter(const std::string& path, const Assurance& assurance);
    void on_tick(const Tick& tick, MissionResult& res) override;
    void on_end(MissionResult& res) override;

private:
    AtomicFile file_; // not open without a trace
    const Assurance& assurance_;
};

} // namespace forager::sim
