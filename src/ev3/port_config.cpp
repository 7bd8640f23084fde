#include "ev3/port_config.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "ev3/ports.hpp"

namespace forager::ev3 {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::string motor_port(std::string_view key, std::string_view value) {
    std::string p = port_name(value);
    if (!is_motor_port(p))
        throw std::invalid_argument(std::string(key) + ": '" + std::string(value) + "' is not a motor port (outA..outD)");
    return p;
}

std::string sensor_port(std::string_view key, std::string_view value) {
    std::string p = port_name(value);
    if (!is_sensor_port(p))
        throw std::invalid_argument(std::string(key) + ": '" + std::string(value) + "' is not a sensor port (in1..in4)");
    return p;
}

Polarity polarity(std::string_view key, std::string_view value) {
    if (value == "normal") return Polarity::normal;
    if (value == "inversed") return Polarity::inversed;
    throw std::invalid_argument(std::string(key) + ": '" + std::string(value) + "' is not a polarity (normal, inversed)");
}

} // namespace

const char* polarity_name(Polarity p) { return p == Polarity::normal ? "normal" : "inversed"; }

const std::vector<std::string>& port_keys() {
    static const std::vector<std::string> keys = {
        "left",  "right",         "gripper",     "left-polarity", "right-polarity", "gripper-polarity",
        "touch", "gripper-light", "floor-light", "ultrasonic"};
    return keys;
}

void set_port(PortConfig& c, std::string_view key, std::string_view value) {
    if (key == "left") c.left.port = motor_port(key, value);
    else if (key == "right") c.right.port = motor_port(key, value);
    else if (key == "gripper") c.gripper.port = motor_port(key, value);
    else if (key == "left-polarity") c.left.polarity = polarity(key, value);
    else if (key == "right-polarity") c.right.polarity = polarity(key, value);
    else if (key == "gripper-polarity") c.gripper.polarity = polarity(key, value);
    else if (key == "touch") c.touch = sensor_port(key, value);
    else if (key == "gripper-light") c.gripper_light = sensor_port(key, value);
    else if (key == "floor-light") c.floor_light = sensor_port(key, value);
    else if (key == "ultrasonic") c.ultrasonic = sensor_port(key, value);
    else {
        std::string known;
        for (const auto& k : port_keys()) known += (known.empty() ? "" : ", ") + k;
        throw std::invalid_argument("unknown key '" + std::string(key) + "' (known: " + known + ")");
    }
}

std::string get_port(const PortConfig& c, std::string_view key) {
    if (key == "left") return c.left.port;
    if (key == "right") return c.right.port;
    if (key == "gripper") return c.gripper.port;
    if (key == "left-polarity") return polarity_name(c.left.polarity);
    if (key == "right-polarity") return polarity_name(c.right.polarity);
    if (key == "gripper-polarity") return polarity_name(c.gripper.polarity);
    if (key == "touch") return c.touch;
    if (key == "gripper-light") return c.gripper_light;
    if (key == "floor-light") return c.floor_light;
    if (key == "ultrasonic") return c.ultrasonic;
    return "";
}

void check_ports(const PortConfig& c) {
    const std::pair<const char*, const std::string*> parts[] = {
        {"left", &c.left.port},   {"right", &c.right.port},           {"gripper", &c.gripper.port},
        {"touch", &c.touch},      {"gripper-light", &c.gripper_light}, {"floor-light", &c.floor_light},
        {"ultrasonic", &c.ultrasonic}};
    for (std::size_t i = 0; i < std::size(parts); ++i)
        for (std::size_t j = i + 1; j < std::size(parts); ++j)
            if (*parts[i].second == *parts[j].second)
                throw std::invalid_argument(std::string("port ") + *parts[i].second + " is given to both " +
                                            parts[i].first + " and " + parts[j].first);
}

void read_port_config(PortConfig& c, const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument(path + ": cannot read: " + std::strerror(errno));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        std::string_view s = line;
        if (const auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
        s = trim(s);
        if (s.empty()) continue;
        const auto eq = s.find('=');
        const std::string where = path + ":" + std::to_string(n) + ": ";
        if (eq == std::string_view::npos) throw std::invalid_argument(where + "expected 'key = value', got '" + std::string(s) + "'");
        try {
            set_port(c, trim(s.substr(0, eq)), trim(s.substr(eq + 1)));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(where + e.what());
        }
    }
    if (in.bad()) throw std::invalid_argument(path + ": cannot read: " + std::strerror(errno));
}

} // namespace forager::ev3
