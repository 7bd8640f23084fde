#pragma once
// Which port each part of the robot is plugged into. Defaults follow the
// paper (gripper on motor C) and the usual EV3 build; docs/ev3.md lists them.
// A config file sets them as `key = value` lines, flags override the file;
// both use the same keys (the flag names without "--").
#include <string>
#include <string_view>
#include <vector>

namespace forager::ev3 {

enum class Polarity { normal, inversed };
const char* polarity_name(Polarity p);

struct MotorPort {
    std::string port;
    Polarity polarity = Polarity::normal;
};

struct PortConfig {
    MotorPort left{"outA"};
    MotorPort right{"outB"};
    MotorPort gripper{"outC"};
    std::string touch = "in1";
    std::string gripper_light = "in2";
    std::string floor_light = "in3";
    std::string ultrasonic = "in4";
};

// The keys, in the order docs/ev3.md lists them.
const std::vector<std::string>& port_keys();

// Sets one key. Throws std::invalid_argument naming the key and the bad value
// (an unknown key, a motor key given a sensor port, a polarity other than
// normal or inversed). Ports are written "outA" or "ev3-ports:outA".
void set_port(PortConfig& c, std::string_view key, std::string_view value);

// The value of one key ("outA", "normal"); "" for an unknown key.
std::string get_port(const PortConfig& c, std::string_view key);

// Throws std::invalid_argument if two parts share a port.
void check_ports(const PortConfig& c);

// Applies a config file on top of `c`: `key = value` lines, `#` comments and
// blank lines. Throws std::invalid_argument "FILE:LINE: ..." on the first bad
// line, or "FILE: cannot read ..." .
void read_port_config(PortConfig& c, const std::string& path);

} // namespace forager::ev3
