#include "sim/monitors/released_at_home.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace forager::sim {

bool ReleasedAtHomeMonitor::on_step(const Step& step, MissionResult& res) {
    const int held = step.world.held_object();
    if (held < 0 && held_before_ >= 0) {
        // The same test as Deliveries': the object where it was let go.
        const Vec p = step.world.object(static_cast<std::size_t>(held_before_));
        const double from_hive = std::hypot(p.x - arena_.hive.center.x, p.y - arena_.hive.center.y);
        char why[96];
        std::snprintf(why, sizeof why, "object %d released %.0f cm from the hive's centre", held_before_, from_hive * 10);
        observe((arena_.home_radius - from_hive) / arena_.home_radius, step.t, p, [&] { return std::string(why); });
        if (!in_home_area(arena_, p)) report(res, step.t, p, why);
    }
    held_before_ = held;
    return false;
}

} // namespace forager::sim
