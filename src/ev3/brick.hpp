#pragma once
// The robot as ev3dev shows it: two large motors for the wheels and the
// medium motor for the gripper (tacho-motor class, run-direct, duty_cycle_sp),
// two colour sensors in COL-REFLECT, the ultrasonic sensor in US-DIST-CM, the
// touch sensor (lego-sensor class) and the battery (power_supply class).
#include <stdexcept>
#include <string>
#include <vector>

#include "core/readings.hpp"
#include "ev3/discovery.hpp"
#include "ev3/port_config.hpp"

namespace forager::ev3 {

// The robot cannot be set up: a device is missing, or does not offer a mode
// it needs. Nothing has been written. forager-ev3 exits 2.
struct SetupError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A device failed or vanished while running. forager-ev3 stops every motor
// and exits 3.
struct HardwareFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Motor {
    const char* role = ""; // "left wheel"
    Device dev;
    Polarity polarity = Polarity::normal;
    std::string duty_path; // dev.dir + "/duty_cycle_sp", written every tick
};

struct Sensor {
    const char* role = ""; // "floor light sensor"
    Device dev;
    const char* mode = ""; // "COL-REFLECT"
    int decimals = 0;      // value0 / 10^decimals is the reading
    std::string value_path; // dev.dir + "/value0", read every tick
};

struct Brick {
    std::string root; // the sysfs class folder, /sys/class on a brick
    Motor left, right, gripper;
    Sensor touch, gripper_light, floor_light, ultrasonic;
    std::string battery; // ROOT/power_supply/lego-ev3-battery
    std::string voltage_path; // battery + "/voltage_now", read every tick
};

// Finds every device by driver and port. Throws SetupError naming each
// missing part and its port, and listing every device that was found.
Brick find_brick(const std::string& root, const PortConfig& ports);

// Motors: stop, brake on stop, polarity, duty 0, run-direct. Sensors: their
// mode (checked against `modes`), then `decimals`. Throws SetupError if a
// sensor lacks its mode, HardwareFault if a write fails.
void start_brick(Brick& b);

// One reading of every sensor. Throws HardwareFault naming the device and
// the attribute ("vanished" when the attribute or its device folder is gone).
Readings read_brick(const Brick& b);

// Writes each motor's duty cycle (-100..100; the gripper's sign is closing).
// Throws HardwareFault as read_brick does.
void drive_brick(const Brick& b, const MotorCommand& c);

// `command` = stop to every motor, then duty 0; never throws. Returns one
// line per motor that could not be stopped (it vanished), empty if all were.
std::vector<std::string> stop_brick(const Brick& b) noexcept;

// The three motors' `command` attribute paths (for the signal-safe stop).
std::vector<std::string> motor_command_paths(const Brick& b);

} // namespace forager::ev3
