#include "sim/monitors/battery_home.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace forager::sim {

void BatteryHomeMonitor::on_tick(const Tick& tick, MissionResult&) {
    end_t_ = tick.t;
    end_pose_ = tick.pose;
    objects_ = tick.world.object_count();
    if (low_t_ < 0 && tick.controller.predicates()[Pred::batt_low]) low_t_ = tick.t;
    if (low_t_ < 0 || home_t_ >= 0) return;
    if (tick.controller.state_path().find("Stopped") != std::string::npos && in_home_area(arena_, {tick.pose.x, tick.pose.y}))
        home_t_ = tick.t;
}

void BatteryHomeMonitor::finish(MissionResult& res) {
    if (low_t_ < 0) return;
    const Vec at{end_pose_.x, end_pose_.y};
    const bool complete = deliveries_.home_count() >= objects_ && in_home_area(arena_, at);
    char why[96];
    if (home_t_ >= 0 || complete) {
        const double t = home_t_ >= 0 ? home_t_ : end_t_;
        std::snprintf(why, sizeof why, "%s %.0f s after the battery went low", home_t_ >= 0 ? "stopped at home" : "every object home",
                      t - low_t_);
        observe(1 - (t - low_t_) / duration_s_, t, at, [&] { return std::string(why); });
        return;
    }
    const double out = std::hypot(at.x - arena_.hive.center.x, at.y - arena_.hive.center.y) - arena_.home_radius;
    std::snprintf(why, sizeof why, "battery low at %.1f s, %s", low_t_,
                  out >= 0 ? "the robot not in the home area" : "the robot at home but not stopped");
    observe(-std::max(out, 0.0) / arena_.home_radius, end_t_, at, [&] { return std::string(why); });
    report(res, end_t_, at, why);
}

} // namespace forager::sim
