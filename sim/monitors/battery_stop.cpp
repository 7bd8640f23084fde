#include "sim/monitors/battery_stop.hpp"

namespace forager::sim {

void BatteryStopMonitor::on_tick(const Tick& tick, MissionResult& res) {
    if (reported_) return;
    const std::string& path = tick.controller.state_path();
    if (&path != leaf_) {
        leaf_ = &path;
        stopped_ = path.find("Stopped") != std::string::npos;
    }
    if (!stopped_) return;
    report(res, tick.t, tick.pose);
    reported_ = true;
}

} // namespace forager::sim
