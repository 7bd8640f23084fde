#include "sim/monitors/recollected.hpp"

namespace forager::sim {

bool RecollectedMonitor::on_step(const Step& step, MissionResult& res) {
    const int held = step.world.held_object();
    if (held >= 0 && held_before_ < 0 && deliveries_.at_home(held)) report(res, step.t, step.pose);
    held_before_ = held;
    return false;
}

} // namespace forager::sim
