#pragma once
// battery-stop: the chart reached Stopped (the battery ran low and the robot
// went home to stop for good). Reported once, when it first happens.
#include "sim/parts/part.hpp"

namespace forager::sim {

class BatteryStopMonitor : public Monitor {
public:
    BatteryStopMonitor() : Monitor("battery-stop") {}
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    bool reported_ = false;
};

} // namespace forager::sim
