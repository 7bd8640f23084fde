#include "sim/monitors/escaped.hpp"

namespace forager::sim {

bool EscapedMonitor::on_step(const Step& step, MissionResult& res) {
    if (!step.world.escaped()) {
        outside_since_ = -1;
    } else if (outside_since_ < 0) {
        outside_since_ = step.t;
    } else if (step.t - outside_since_ >= grace_s_) {
        report(res, outside_since_, step.pose);
        return true;
    }
    return false;
}

} // namespace forager::sim
