#pragma once
// battery-stop: the chart reached Stopped (the battery ran low and the robot
// went home to stop for good). Reported once, when it first happens.
#include <string>

#include "sim/parts/part.hpp"

namespace forager::sim {

class BatteryStopMonitor : public Monitor {
public:
    BatteryStopMonitor() : Monitor("battery-stop") {}
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    bool reported_ = false;
    const std::string* leaf_ = nullptr; // the leaf of the last tick (its path, owned by the chart's graph)
    bool stopped_ = false;              // whether that path is in Stopped (found once per leaf)
};

} // namespace forager::sim
