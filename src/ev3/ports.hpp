#pragma once
// EV3 port names. Older ev3dev kernels write a device's address as "outA" /
// "in1", current ev3dev-stretch kernels as "ev3-ports:outA"; both name the
// same port, and so may a user.
#include <string>
#include <string_view>

namespace forager::ev3 {

// "ev3-ports:outA" -> "outA", "outA" -> "outA"; anything else comes back
// unchanged (and so matches no port).
std::string port_name(std::string_view address);

bool is_motor_port(std::string_view port);  // outA .. outD
bool is_sensor_port(std::string_view port); // in1 .. in4

} // namespace forager::ev3
