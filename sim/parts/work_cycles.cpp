#include "sim/parts/work_cycles.hpp"

namespace forager::sim {

bool resting(Phase phase) { return phase == Phase::Rest || phase == Phase::Stopped; }

void WorkCycles::on_tick(const Tick& tick, MissionResult& res) {
    const Phase phase = tick.controller.clocks().phase;
    const bool now = resting(phase);
    if (now && !resting_before_ && phase == Phase::Rest) ++res.rests;
    if (!now && resting_before_ && phase != Phase::Stopped) ++res.work_cycles;
    resting_before_ = now;
}

} // namespace forager::sim
