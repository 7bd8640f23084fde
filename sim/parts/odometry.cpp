#include "sim/parts/odometry.hpp"

#include <cmath>

#include "sim/recording.hpp"

namespace forager::sim {

void Odometry::on_tick(const Tick& tick, MissionResult& res) {
    const std::string& path = tick.controller.state_path();
    if (&path != leaf_) {
        leaf_ = &path;
        slot_ = &res.time_in[top_state(path)]; // std::map: the slot stays where it is
    }
    *slot_ += control_dt_;
}

bool Odometry::on_step(const Step& step, MissionResult& res) {
    const double dx = step.pose.x - last_.x, dy = step.pose.y - last_.y;
    if (dx != 0 || dy != 0) res.distance_dm += std::hypot(dx, dy); // a resting robot adds hypot(0, 0) = 0
    last_ = {step.pose.x, step.pose.y};
    return false;
}

} // namespace forager::sim
