#pragma once
// battery-away: the battery went low (the latched batt_low predicate) and the
// mission ended with the robot not Stopped in the home area. A mission that
// ends because every object is home is over before the robot could stop: it
// passes when the robot is in the home area. Reported once, at the end.
// Its margin, `battery-home`: 1 if the battery never went low; when the robot
// stopped at home, 1 - (time from battery low to stopped at home) / duration;
// otherwise minus how far the robot ended outside the home area, in home radii
// (at least 0.001 below 0: stopped short, or at home but still moving).
#include "sim/parts/deliveries.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

class BatteryHomeMonitor : public Monitor {
public:
    BatteryHomeMonitor(const Arena& arena, const Deliveries& deliveries, double duration_s)
        : Monitor("battery-away", "battery-home", "the battery never went low"), arena_(arena), deliveries_(deliveries),
          duration_s_(duration_s) {}
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    void finish(MissionResult& res) override;

    const Arena& arena_;
    const Deliveries& deliveries_; // whether every object is home at the end
    double duration_s_;            // MissionOptions::duration_s
    double low_t_ = -1;            // when batt_low first held (-1: never)
    double home_t_ = -1;           // when the robot was first Stopped in the home area after that (-1: not yet)
    double end_t_ = 0;             // the last tick's time
    Pose end_pose_;                // and the robot there
    std::size_t objects_ = 0;      // how many objects the world holds
};

} // namespace forager::sim
