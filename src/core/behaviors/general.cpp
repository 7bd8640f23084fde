#include "core/behaviors/general.hpp"

#include <algorithm>
#include <cmath>

#include "core/behaviors/basic.hpp"

namespace forager::general {

MotorCommand Wandering::act(double now_s, const Params& p) {
    if (!drawn || now_s >= next_draw_s) {
        if (p.wander == WanderMode::RandomMoves) {
            // The paper's first strategy: forward, left or right, drawn at random.
            const int power = (p.wander_min_power + p.wander_max_power) / 2;
            const int move = rng.uniform(0, 2);
            left = move == 1 ? -power : power;
            right = move == 2 ? -power : power;
        } else {
            left = rng.uniform(p.wander_min_power, p.wander_max_power);
            right = rng.uniform(p.wander_min_power, p.wander_max_power);
        }
        next_draw_s = now_s + p.wander_period_s;
        drawn = true;
    }
    return basic::forward(left, right);
}

MotorCommand edge_following(double floor_light, const Params& p) {
    const double turn = p.edge_gain * (floor_light - p.edge_target_light);
    const auto clamp = [](double v) { return static_cast<int>(std::lround(std::clamp(v, -100.0, 100.0))); };
    return basic::forward(clamp(p.edge_speed + turn), clamp(p.edge_speed - turn));
}

MotorCommand edge_following_line_left(double floor_light, const Params& p) {
    const MotorCommand m = edge_following(floor_light, p);
    return basic::forward(m.right, m.left);
}

MotorCommand rest() { return {0, 0, 0}; }

MotorCommand Avoid::act(Phase phase, const Params& p) const {
    if (phase == Phase::Backoff) return basic::backoff(p.backoff_power);
    return turn_left ? basic::turn_left(p.turn_power) : basic::turn_right(p.turn_power);
}

MotorCommand scan_for_hive(Phase phase, const Readings& r, const Params& p) {
    if (phase == Phase::EdgeFollow) return edge_following(r.floor_light, p);
    if (phase == Phase::Align) return basic::turn_left(p.turn_power);
    return basic::forward(p.straight_power);
}

} // namespace forager::general
