#include "sim/parts/faults.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace forager::sim {

std::string faults_label(const Faults& f) {
    std::string s;
    char b[96];
    const auto add = [&](const char* text) { s += (s.empty() ? "" : " ") + std::string(text); };
    if (f.noise_scale != 1) { std::snprintf(b, sizeof b, "noise=%g", f.noise_scale); add(b); }
    if (f.drop_rate > 0) { std::snprintf(b, sizeof b, "drop=%g", f.drop_rate); add(b); }
    if (f.touch_stuck_from_s >= 0) { std::snprintf(b, sizeof b, "touch-stuck=%g-%g", f.touch_stuck_from_s, f.touch_stuck_to_s); add(b); }
    if (f.motor_imbalance != 0) { std::snprintf(b, sizeof b, "imbalance=%g", f.motor_imbalance); add(b); }
    if (f.battery_start_mv > 0) { std::snprintf(b, sizeof b, "battery=%g", f.battery_start_mv); add(b); }
    return s;
}

RobotSpec faulty_robot(const RobotSpec& robot, const Faults& f) {
    RobotSpec spec = robot;
    spec.light_noise *= f.noise_scale;
    spec.us_noise_cm *= f.noise_scale;
    if (f.battery_start_mv > 0) spec.battery_start_mv = f.battery_start_mv;
    return spec;
}

FaultInjector::FaultInjector(const Faults& f, std::uint64_t seed) : faults_(f), rng_(Rng::seeded(seed, 300)) {}

Readings FaultInjector::sense(Readings r, double t) {
    if (faults_.drop_rate > 0) {
        const bool dropped = rng_.unit() < faults_.drop_rate; // one draw every tick
        if (have_previous_ && dropped) r = previous_;
        previous_ = r;
        have_previous_ = true;
    }
    if (faults_.touch_stuck_from_s >= 0 && t >= faults_.touch_stuck_from_s && t <= faults_.touch_stuck_to_s) r.touch = true;
    return r;
}

MotorCommand FaultInjector::command(const MotorCommand& cmd) const {
    MotorCommand applied = cmd;
    if (faults_.motor_imbalance != 0)
        applied.right = static_cast<int>(std::lround(cmd.right * (1.0 - faults_.motor_imbalance)));
    return applied;
}

} // namespace forager::sim
