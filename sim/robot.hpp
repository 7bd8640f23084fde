#pragma once
// The simulated robot: a LEGO EV3 educator-like base, in decimetres, seconds
// and millivolts. Plain data; sim/world.cpp gives it a body.
namespace forager::sim {

struct RobotSpec {
    double length = 1.8;          // body, 18 cm along the heading
    double width = 1.2;           // 12 cm
    double mass_kg = 0.6;
    double wheel_radius = 0.28;   // 56 mm wheels
    double track = 1.2;           // 12 cm between the wheels
    double max_wheel_dps = 1050;  // EV3 large motor at power 100
    double motor_tau_s = 0.1;     // first-order lag from power to wheel speed
    double max_traction_n = 4.0;  // beyond this the wheels slip (pushed hard)
    // Sensors in the body frame (x forward, y left), from the body centre.
    double floor_sensor_x = 0.85;  // floor light sensor, front centre, looking down
    double floor_sensor_y = 0.0;   // ... and its offset to the left (negative: right)
    double jaws_depth = 0.6;       // gripper opening in front of the body ...
    double jaws_half_width = 0.45; // ... 9 cm wide
    double bumper_depth = 0.2;     // touch bumpers at the front corners, beside the jaws
    double touch_force_n = 0.5;    // pressed at this push (a free 10 g object slides at 0.04 N)
    double us_half_angle_deg = 10; // ultrasonic cone
    // The ultrasonic looks slightly upward (paper, section 4): it sees the tall
    // hive, not the low obstacle, so "< 50 cm" means the hive.
    double us_beam_height = 1.5;
    int us_rays = 5;
    double gripper_close_s = 0.8;  // full close at gripper power 50
    // Noise (standard deviations), drawn from the mission's seed.
    double light_noise = 1.0;    // reflect units
    double us_noise_cm = 0.5;
    // Battery: starts here and drains with motor load.
    double battery_start_mv = 8000;
    double battery_drain_mv_s = 1.0; // at full power on both wheels
};

} // namespace forager::sim
