#include "core/readings.hpp"

#include <cmath>

namespace forager {
namespace {
std::optional<std::string> check(const char* name, double v, double lo, double hi) {
    if (std::isnan(v)) return std::string("reading ") + name + " is NaN";
    if (v < lo || v > hi)
        return std::string("reading ") + name + " = " + std::to_string(v) + " is outside " +
               std::to_string(lo) + ".." + std::to_string(hi);
    return std::nullopt;
}
} // namespace

std::optional<std::string> invalid_reading(const Readings& r) {
    if (auto e = check("floor_light", r.floor_light, 0, 100)) return e;
    if (auto e = check("gripper_light", r.gripper_light, 0, 100)) return e;
    if (auto e = check("ultrasonic_cm", r.ultrasonic_cm, 0, 255)) return e;
    if (auto e = check("battery_mv", r.battery_mv, 0, 20000)) return e;
    return std::nullopt;
}

} // namespace forager
