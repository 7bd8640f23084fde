#include "ev3/ports.hpp"

namespace forager::ev3 {

std::string port_name(std::string_view address) {
    constexpr std::string_view prefix = "ev3-ports:";
    if (address.substr(0, prefix.size()) == prefix) address.remove_prefix(prefix.size());
    return std::string(address);
}

bool is_motor_port(std::string_view p) { return p.size() == 4 && p.substr(0, 3) == "out" && p[3] >= 'A' && p[3] <= 'D'; }

bool is_sensor_port(std::string_view p) { return p.size() == 3 && p.substr(0, 2) == "in" && p[2] >= '1' && p[2] <= '4'; }

} // namespace forager::ev3
