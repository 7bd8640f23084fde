// Sim in the loop: the simulator serves a fake ev3dev sysfs tree. It writes the
// sensor attributes from the simulated world and reads the motor attributes
// forager-ev3 (the ARM binary, under qemu) writes, in real time scaled by the
// same speed-up forager-ev3 runs its clock at. Exits 0 once an object is
// delivered, 1 when the time runs out.
// Usage: forager_sim_in_loop SYSFS_ROOT SCENARIO.toml SPEEDUP MAX_SIM_SECONDS
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "sim/scenario.hpp"
#include "sim/world.hpp"

using namespace forager;
using Clock = std::chrono::steady_clock;

namespace {
std::string root;

// Replaced by rename, as the test scripts do: a reader never sees half a value.
void put(const std::string& path, long value) {
    {
        std::ofstream out(path + ".new", std::ios::trunc);
        out << value << '\n';
    }
    std::rename((path + ".new").c_str(), path.c_str());
}
std::string get(const std::string& path) {
    std::ifstream in(path);
    std::string s;
    std::getline(in, s);
    return s;
}
// What a motor is told: its duty cycle while in run-direct, else nothing.
int power_of(const std::string& motor) {
    if (get(motor + "/command") != "run-direct") return 0;
    const std::string d = get(motor + "/duty_cycle_sp");
    return d.empty() ? 0 : std::atoi(d.c_str());
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: forager_sim_in_loop SYSFS_ROOT SCENARIO.toml SPEEDUP MAX_SIM_SECONDS\n");
        return 2;
    }
    root = argv[1];
    const sim::Scenario sc = sim::load_scenario(argv[2]);
    const double speedup = std::atof(argv[3]), max_s = std::atof(argv[4]);
    // The fake tree's layout (tests/ev3/fake_sysfs.sh).
    const std::string left = root + "/tacho-motor/motor2", right = root + "/tacho-motor/motor0",
                      grip = root + "/tacho-motor/motor1", floor_light = root + "/lego-sensor/sensor0/value0",
                      touch = root + "/lego-sensor/sensor1/value0", sonar = root + "/lego-sensor/sensor2/value0",
                      grip_light = root + "/lego-sensor/sensor3/value0",
                      battery = root + "/power_supply/lego-ev3-battery/voltage_now";
    sim::World world(sc.arena, sc.robot, sc.params.seed);
    const double dt = 1.0 / 60;
    double t = 0;
    int held_before = -1;
    const auto t0 = Clock::now();
    while (t < max_s) {
        const double target = std::chrono::duration<double>(Clock::now() - t0).count() * speedup;
        if (t >= target) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            continue;
        }
        // Sense, then act on what forager-ev3 wrote, one physics step at a time.
        const Readings r = world.sense();
        put(floor_light, std::lround(r.floor_light));
        put(grip_light, std::lround(r.gripper_light));
        put(sonar, std::lround(r.ultrasonic_cm * 10)); // US-DIST-CM: millimetres, decimals 1
        put(touch, r.touch ? 1 : 0);
        put(battery, std::lround(r.battery_mv * 1000));
        const MotorCommand cmd{power_of(left), power_of(right), power_of(grip)};
        world.step(dt, cmd);
        t += dt;
        const int held = world.held_object();
        if (held < 0 && held_before >= 0) {
            const sim::Vec o = world.object(static_cast<std::size_t>(held_before));
            const double d = std::hypot(o.x - sc.arena.hive.center.x, o.y - sc.arena.hive.center.y);
            std::printf("sim: object %d released at %.1f s, %.0f cm from the hive\n", held_before, t, d * 10);
            if (d < sc.arena.home_radius) {
                std::printf("sim: delivered at %.1f s simulated\n", t);
                return 0;
            }
        }
        if (held >= 0 && held_before < 0) std::printf("sim: object %d grasped at %.1f s\n", held, t);
        held_before = held;
    }
    std::printf("sim: no delivery in %.0f s simulated\n", max_s);
    return 1;
}
