#pragma once
// Counts the work cycles and the rests between them (MissionResult::work_cycles,
// rests): a rest is entering Rest; a work cycle starts when a rest ends in
// anything but Stopped.
#include "sim/parts/part.hpp"

namespace forager::sim {

// Rest and Stopped hold the robot still: no work, and no search for the stuck monitor.
bool resting(Phase phase);

class WorkCycles : public MissionPart {
public:
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    bool resting_before_ = false; // on the previous tick
};

} // namespace forager::sim
