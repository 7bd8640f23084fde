#pragma once
// Where the time and the wheels went: seconds in each top-level state
// (MissionResult::time_in, per control tick) and the distance driven
// (MissionResult::distance_dm, per physics step).
#include <string>

#include "sim/parts/part.hpp"

namespace forager::sim {

class Odometry : public MissionPart {
public:
    Odometry(Vec start, double control_dt) : last_(start), control_dt_(control_dt) {}
    void on_tick(const Tick& tick, MissionResult& res) override;
    bool on_step(const Step& step, MissionResult& res) override;

private:
    Vec last_;          // the robot after the previous step
    double control_dt_; // seconds a control tick stands for
    // The leaf of the last tick (its path, owned by the chart's graph) and its
    // top-level state's slot in time_in: a tick in the same leaf skips the
    // substring and the map look-up.
    const std::string* leaf_ = nullptr;
    double* slot_ = nullptr;
};

} // namespace forager::sim
