#include "sim/monitors/battery_stop.hpp"

namespace forager::sim {

void BatteryStopMonitor::on_tick(const Tick& tick, MissionResult& res) {
    if (reported_ || tick.controller.state_path().find("Stopped") == std::string::npos) return;
    report(res, tick.t, tick.pose);
    reported_ = true;
}

} // namespace forager::sim
