#pragma once
// The Box2D world of one mission: top-down, zero gravity, fixed time step.
// The touch bumpers are solid and press at a force threshold: a lone 10 g
// object slides away from them, one jammed against the hive, a pile or the
// obstacle presses them (the paper's crowded home area).
// Objects drag on the floor through friction joints to a ground body (Box2D's
// top-down friction); the robot's wheels cancel its sideways velocity each
// step up to the traction limit. Deterministic for a given arena and seed.
#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "core/readings.hpp"
#include "core/rng.hpp"
#include "sim/arena.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

struct Pose {
    double x = 0, y = 0, heading = 0;
};

class World {
public:
    World(const Arena& arena, const RobotSpec& spec, std::uint64_t seed);
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Advances physics by dt under the motor command (powers -100..100).
    void step(double dt, const MotorCommand& cmd);
    // What the sensors read now.
    Readings sense();

    Pose pose() const;
    double battery_mv() const { return battery_mv_; }
    double wheel_speed_left() const { return wheel_l_; }  // dm/s
    int held_object() const { return held_; }              // index, -1 if none
    std::size_t object_count() const { return objects_.size(); }
    Vec object(std::size_t i) const;
    // The robot's body corners are all outside the line's outer edge.
    bool escaped() const;

private:
    // Sums the normal impulse the bumpers take from anything but the robot and
    // the object it holds, over one physics step.
    struct BumperForce : b2ContactListener {
        const World* world = nullptr;
        double impulse = 0;
        void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override;
    };

    // Whether a ray could reach a box that echoes (bounding circles, with a
    // margin): the ultrasonic skips Box2D's ray cast when none could, which
    // changes no reading and spares most casts (docs/simulator.md, Speed).
    bool might_echo(Vec from, double dx, double dy, double length) const;

    Vec to_world(double bx, double by) const;
    bool in_jaws(Vec p) const;
    double floor_light_at(Vec p) const;
    void drive(double dt);

    Arena arena_;
    RobotSpec spec_;
    Rng noise_;
    Rng far_noise_; // the far floor sensor's, a stream of its own: without the mux the other draws are as before issue 23
    std::unique_ptr<b2World> world_;
    b2Body* ground_ = nullptr;
    b2Body* robot_ = nullptr;
    std::vector<b2Body*> objects_;
    struct Echo { Vec centre; double radius; };
    std::vector<Echo> echoes_; // the hive and tall obstacles
    struct Ray { double offset, c, s; };
    std::vector<Ray> rays_; // the ultrasonic's rays: angle from the heading, its cos and sin
    b2Joint* grip_ = nullptr;
    BumperForce bumper_contacts_;
    double bumper_force_n_ = 0; // over the last step
    int held_ = -1;
    double wheel_l_ = 0, wheel_r_ = 0; // actual wheel rim speeds
    double target_l_ = 0, target_r_ = 0;
    double gripper_ = 0;
    double battery_mv_ = 0;
    double time_s_ = 0; // simulated time, for the mux's reads

    // Odometry: this robot's errors (drawn once from the seed) and what its
    // tachometers and gyro have counted so far, before rounding.
    struct Odometry {
        double wheel_l = 1, wheel_r = 1;  // true wheel diameter over the nominal
        double gyro_cw = 1, gyro_ccw = 1; // gyro reading over the true turn, by sense
        double gyro_drift_dps = 0;
        double deg_per_dm_l = 0, deg_per_dm_r = 0; // a tachometer's degrees per decimetre of its rim
        double tacho_l_deg = 0, tacho_r_deg = 0;
        double gyro_deg = 0;
        double last_angle = 0;           // the body's angle at the last count (rad)
    } odo_;
    static Odometry draw_odometry(const RobotSpec& spec, std::uint64_t seed, double heading);
    void count_odometry(double dt);

    // The mux's channels as last read (ultrasonic, touch, gyro), and when it reads next.
    struct MuxRead {
        double ultrasonic_cm = 255;
        bool touch = false;
        double gyro_deg = 0;
    } mux_;
    double mux_next_s_ = 0;
    double ultrasonic_cm();
};

} // namespace forager::sim
