#include "sim/monitors/delivers.hpp"

#include <cstdio>
#include <string>

namespace forager::sim {

bool DeliversMonitor::on_step(const Step& step, MissionResult&) {
    end_t_ = step.t;
    end_pose_ = step.pose;
    objects_ = step.world.object_count();
    return false;
}

void DeliversMonitor::finish(MissionResult& res) {
    const std::size_t home = deliveries_.home_count();
    const Vec at{end_pose_.x, end_pose_.y};
    char why[64];
    if (home >= objects_) {
        std::snprintf(why, sizeof why, "all %zu home at %.1f s", objects_, end_t_);
        observe((duration_s_ - end_t_) / duration_s_, end_t_, at, [&] { return std::string(why); });
        return;
    }
    std::snprintf(why, sizeof why, "%zu of %zu not home", objects_ - home, objects_);
    observe(-static_cast<double>(objects_ - home) / static_cast<double>(objects_), end_t_, at, [&] { return std::string(why); });
    report(res, end_t_, at, why);
}

} // namespace forager::sim
