#include "ev3/brick.hpp"

#include <type_traits>

#include "ev3/sysfs.hpp"

namespace forager::ev3 {
namespace {

constexpr const char* kLargeMotor = "lego-ev3-l-motor";
constexpr const char* kMediumMotor = "lego-ev3-m-motor";
constexpr const char* kColor = "lego-ev3-color";
constexpr const char* kUltrasonic = "lego-ev3-us";
constexpr const char* kTouch = "lego-ev3-touch";
constexpr const char* kBattery = "power_supply/lego-ev3-battery";

std::string where(const Device& d) { return d.driver + " on " + d.port + ", " + d.cls + "/" + d.name; }

// A failed access after discovery: the attribute or the device folder gone
// means unplugged. The kernel removes an unplugged device's folder at once (an
// attribute still open then fails with ENODEV); a folder removed file by file,
// as `rm -rf` does in tests, outlives its files for a moment.
[[noreturn]] void fault(const char* role, const Device& d, const SysfsError& e) {
    if (e.gone() || !is_dir(d.dir)) throw HardwareFault(std::string(role) + " (" + where(d) + ") vanished");
    throw HardwareFault(std::string(role) + " (" + where(d) + "): " + e.what());
}

template <class Part>
void expect(Part& part, const char* role, const char* driver, const std::string& port, const std::vector<Device>& found,
            std::string& missing) {
    part.role = role;
    if (const Device* d = find_device(found, driver, port)) {
        part.dev = *d;
        if constexpr (std::is_same_v<Part, Motor>) part.duty_path = d->dir + "/duty_cycle_sp";
        else part.value_path = d->dir + "/value0";
        return;
    }
    missing += missing.empty() ? "" : "; ";
    missing += std::string("no ") + driver + " (" + role + ") on port " + port;
}

double read_value(const Sensor& s, double lo, double hi) {
    long raw = 0;
    try {
        raw = read_long(s.value_path);
    } catch (const SysfsError& e) {
        fault(s.role, s.dev, e);
    }
    static constexpr double kTen[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6};
    const double v = static_cast<double>(raw) / kTen[s.decimals];
    if (!(v >= lo && v <= hi))
        throw HardwareFault(std::string(s.role) + " (" + where(s.dev) + "): value0 " + std::to_string(raw) +
                            " is outside " + std::to_string(static_cast<int>(lo)) + ".." +
                            std::to_string(static_cast<int>(hi)));
    return v;
}

void start_motor(const Motor& m) {
    const std::string& d = m.dev.dir;
    try {
        write_attr(d + "/command", "stop");
        write_attr(d + "/stop_action", "brake");
        write_attr(d + "/polarity", polarity_name(m.polarity));
        write_attr(d + "/duty_cycle_sp", "0");
        write_attr(d + "/command", "run-direct");
    } catch (const SysfsError& e) {
        fault(m.role, m.dev, e);
    }
}

void start_sensor(Sensor& s) {
    const std::string& d = s.dev.dir;
    try {
        const std::string modes = " " + read_attr(d + "/modes") + " ";
        if (modes.find(std::string(" ") + s.mode + " ") == std::string::npos)
            throw SetupError(std::string(s.role) + " (" + where(s.dev) + ") has no mode " + s.mode + " (modes:" +
                             modes.substr(0, modes.size() - 1) + ")");
        write_attr(d + "/mode", s.mode);
        const std::string now = read_attr(d + "/mode");
        if (now != s.mode)
            throw SetupError(std::string(s.role) + " (" + where(s.dev) + ") is in mode '" + now + "' after setting " +
                             s.mode);
        s.decimals = static_cast<int>(read_long(d + "/decimals"));
    } catch (const SysfsError& e) {
        fault(s.role, s.dev, e);
    }
    if (s.decimals < 0 || s.decimals > 6)
        throw HardwareFault(std::string(s.role) + " (" + where(s.dev) + "): decimals " + std::to_string(s.decimals) +
                            " is outside 0..6");
}

void drive(const Motor& m, int power) {
    if (power > 100) power = 100;
    if (power < -100) power = -100;
    try {
        write_attr(m.duty_path, std::to_string(power));
    } catch (const SysfsError& e) {
        fault(m.role, m.dev, e);
    }
}

} // namespace

Brick find_brick(const std::string& root, const PortConfig& ports) {
    const std::vector<Device> motors = list_devices(root, "tacho-motor");
    const std::vector<Device> sensors = list_devices(root, "lego-sensor");
    Brick b;
    b.root = root;
    std::string missing;
    expect(b.left, "left wheel", kLargeMotor, ports.left.port, motors, missing);
    expect(b.right, "right wheel", kLargeMotor, ports.right.port, motors, missing);
    expect(b.gripper, "gripper", kMediumMotor, ports.gripper.port, motors, missing);
    expect(b.touch, "touch sensor", kTouch, ports.touch, sensors, missing);
    expect(b.gripper_light, "gripper light sensor", kColor, ports.gripper_light, sensors, missing);
    expect(b.floor_light, "floor light sensor", kColor, ports.floor_light, sensors, missing);
    expect(b.ultrasonic, "ultrasonic sensor", kUltrasonic, ports.ultrasonic, sensors, missing);
    b.left.polarity = ports.left.polarity;
    b.right.polarity = ports.right.polarity;
    b.gripper.polarity = ports.gripper.polarity;
    b.touch.mode = "TOUCH";
    b.gripper_light.mode = b.floor_light.mode = "COL-REFLECT";
    b.ultrasonic.mode = "US-DIST-CM";
    b.battery = root + "/" + kBattery;
    b.voltage_path = b.battery + "/voltage_now";
    if (!is_dir(b.battery)) missing += std::string(missing.empty() ? "" : "; ") + "no battery (" + kBattery + ")";
    if (!missing.empty()) {
        std::vector<Device> all = motors;
        all.insert(all.end(), sensors.begin(), sensors.end());
        throw SetupError(missing + "; found in " + root + ": " + describe(all));
    }
    return b;
}

void start_brick(Brick& b) {
    for (const Motor* m : {&b.left, &b.right, &b.gripper}) start_motor(*m);
    for (Sensor* s : {&b.touch, &b.gripper_light, &b.floor_light, &b.ultrasonic}) start_sensor(*s);
}

Readings read_brick(const Brick& b) {
    Readings r;
    r.floor_light = read_value(b.floor_light, 0, 100);
    r.gripper_light = read_value(b.gripper_light, 0, 100);
    r.ultrasonic_cm = read_value(b.ultrasonic, 0, 255);
    r.touch = read_value(b.touch, 0, 1) != 0;
    long uv = 0;
    try {
        uv = read_long(b.voltage_path);
    } catch (const SysfsError& e) {
        if (e.gone() || !is_dir(b.battery)) throw HardwareFault("battery (" + b.battery + ") vanished");
        throw HardwareFault(std::string("battery: ") + e.what());
    }
    // voltage_now is in microvolts; an EV3 runs on 6 AA cells or a 7.4 V pack.
    if (uv < 0 || uv > 20'000'000)
        throw HardwareFault("battery: voltage_now " + std::to_string(uv) + " uV is outside 0..20000000 (" + b.voltage_path + ")");
    r.battery_mv = static_cast<double>(uv) / 1000.0;
    return r;
}

void drive_brick(const Brick& b, const MotorCommand& c) {
    drive(b.left, c.left);
    drive(b.right, c.right);
    drive(b.gripper, c.gripper);
}

std::vector<std::string> stop_brick(const Brick& b) noexcept {
    std::vector<std::string> failed;
    for (const Motor* m : {&b.left, &b.right, &b.gripper}) {
        if (m->dev.dir.empty()) continue;
        try {
            write_attr(m->dev.dir + "/command", "stop");
        } catch (const SysfsError& e) {
            try {
                failed.push_back(std::string(m->role) + " (" + where(m->dev) + "): " + e.what());
            } catch (...) {
            }
            continue;
        } catch (...) {
            continue;
        }
        try {
            write_attr(m->dev.dir + "/duty_cycle_sp", "0");
        } catch (...) {
            // Stopped already; a leftover duty only matters to the next run-direct, which sets its own.
        }
    }
    return failed;
}

std::vector<std::string> motor_command_paths(const Brick& b) {
    return {b.left.dev.dir + "/command", b.right.dev.dir + "/command", b.gripper.dev.dir + "/command"};
}

} // namespace forager::ev3
