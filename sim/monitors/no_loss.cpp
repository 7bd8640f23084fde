#include "sim/monitors/no_loss.hpp"

#include <cstdio>
#include <limits>
#include <string>

namespace forager::sim {

double NoLossMonitor::value(Vec p) const {
    const double r = arena_.object_radius;
    const double in = arena_.line_width / 2 - line_distance(arena_, p); // the centre's depth inside the outer edge
    return (in + r) / (2 * r);
}

bool NoLossMonitor::on_step(const Step& step, MissionResult&) {
    const std::size_t n = step.world.object_count();
    if (at_.size() != n) {
        const double nowhere = std::numeric_limits<double>::quiet_NaN(); // equal to no position
        at_.assign(n, Vec{nowhere, nowhere});
        out_since_.assign(n, -1);
    }
    end_t_ = step.t;
    for (std::size_t i = 0; i < n; ++i) {
        // An object that has not moved (most lie still, asleep in Box2D) keeps its depth.
        const Vec p = step.world.object(i);
        if (p.x == at_[i].x && p.y == at_[i].y) continue;
        at_[i] = p;
        const bool out = value(at_[i]) < 0;
        if (!out) out_since_[i] = -1;
        else if (out_since_[i] < 0) out_since_[i] = step.t;
    }
    return false;
}

void NoLossMonitor::finish(MissionResult& res) {
    for (std::size_t i = 0; i < at_.size(); ++i) {
        if (deliveries_.at_home(static_cast<int>(i))) continue;
        const double v = value(at_[i]);
        const bool lost = out_since_[i] >= 0;
        char why[96];
        if (lost) std::snprintf(why, sizeof why, "object %zu wholly over the line since %.1f s", i, out_since_[i]);
        else std::snprintf(why, sizeof why, "object %zu ends %.1f cm past the line's outer edge", i, (1 - v) * 2 * arena_.object_radius * 10);
        observe(v, lost ? out_since_[i] : end_t_, at_[i], [&] { return std::string(why); });
        if (lost) report(res, out_since_[i], at_[i], why);
    }
}

} // namespace forager::sim
