#pragma once
// The one parameter set. Defaults marked "paper" are the paper's values;
// the others are forager's choices where the paper gives none (docs/parameters.md).
#include <cstdint>

namespace forager {

// How Wandering moves (paper, section 4, "Wandering Strategy"): first random
// forward, left and right moves; finally random power on each motor. forager
// adds three search strategies from the literature (docs/strategies.md):
// Ballistic (straight runs, a random bounce off the line: Poll & Kilpatrick
// 2016), Persistent (exponential runs, then a random turn: Tejedor, Voituriez &
// Benichou 2012) and Levy (truncated power-law runs, the same turns).
enum class WanderMode : std::uint8_t { MotorPower, RandomMoves, Ballistic, Persistent, Levy };

// How the robot leaves home after a release or a rest (paper, section 4, "Exit
// Home Strategy"): first edge following for a while, finally back off and turn.
// The two are different charts' ExitHome submachines (make_chart).
enum class ExitMode : std::uint8_t { BackoffTurn, EdgeFollow };
// Its spelling on the command lines (--exit-home) and in sweep labels.
constexpr const char* exit_mode_name(ExitMode m) { return m == ExitMode::EdgeFollow ? "edge-follow" : "backoff-turn"; }

struct Params {
    // Sensor predicates (paper, section 2).
    double object_light_above = 50.0; // gripper light > 50: object found
    double edge_light_below = 30.0;   // floor light < 30: edge (black line)
    double hive_cm_below = 50.0;      // ultrasonic < 50 cm: hive
    // forager: the hive is near (fixed: a touch there is the pile of delivered
    // objects, not the obstacle). Must not be below hive_cm_below.
    double near_hive_cm_below = 100.0;
    double battery_low_mv = 7000.0;   // voltage < 7000 mV: battery low

    // Timers (paper).
    double work_s = 300.0;   // five minutes of work ...
    double rest_s = 120.0;   // ... then two minutes of rest
    double backoff_s = 3.0;  // avoid: back off three seconds ...
    double turn_s = 1.0;     // ... then turn left or right for one second

    // Edge following (paper): speed 30, proportional gain 0.7 on floor light.
    int edge_speed = 30;
    double edge_gain = 0.7;
    double edge_target_light = 40.0; // forager: midway between black (~5) and white (~75)

    // forager's choices for what the paper leaves open.
    double grip_s = 1.0;          // time for the gripper to close or open
    int gripper_power = 50;       // medium motor power while closing/opening
    int straight_power = 30;      // straight run to the line (same speed as edge following)
    double straight_max_s = 20.0; // fixed: a straight run home this long is blocked (the largest family arena's diagonal at speed 30 takes 19 s)
    // fixed (change 22): while searching, back off this long at this power (15 cm) instead of backoff_s:
    // half a search was spent in 3 s backoffs, and a short one rarely reaches a line behind the robot.
    double reverse_s = 1.0;
    int reverse_power = 30;
    int backoff_power = 15;       // reverse power while backing off: 3 s is then 23 cm (at 30, 45 cm: too far for a 1.2 m area)
    int turn_power = 30;          // wheel power while turning in place
    int wander_min_power = 20;    // wandering draws each wheel's power from
    int wander_max_power = 50;    //   [min, max] ...
    double wander_period_s = 1.0; //   ... and draws again after this long
    WanderMode wander = WanderMode::MotorPower; // the paper's final strategy
    int wander_run_power = 40;          // Ballistic, Persistent, Levy: both wheels on a run (dev seeds: 40 over 30 and 50)
    int wander_bounce_min_power = 10;   // Ballistic: Search's avoid turns turn_s at a power drawn from [min, ...
    int wander_bounce_max_power = 40;   //   ... max] (about 45-190 degrees in the simulator), the random bounce
    double wander_run_mean_s = 4.0;     // Persistent: mean of the exponential run durations (dev seeds: 4 over 2, 8, 16)
    double wander_levy_alpha = 1.5;     // Levy: tail exponent, P(run > t) ~ t^-alpha ...
    double wander_levy_min_s = 1.0;     //   ... from this shortest run ...
    double wander_levy_max_s = 60.0;    //   ... truncated at this longest (dev seeds: 60 over 30, 120)
    double wander_reorient_max_s = 1.25; // Persistent, Levy: the turn in place at turn_power lasts U[0, this] (30: up to about 180 degrees)
    bool exit_turn_random = false; // leaving home: turn right, toward the area (false), or to a random side (true)
    ExitMode exit_home = ExitMode::BackoffTurn; // the paper's final strategy
    double exit_follow_s = 8.0;   // ExitMode::EdgeFollow: follow the line away from home this long (about 1.2 m)

    // Path integration and the way home that knows where home is (issue 23;
    // docs/fixed-chart.md changes 24-26). forager's values, measured from the
    // robot to build (docs/ev3.md).
    double wheel_diameter_cm = 5.6;   // nominal: the tachometers' degrees to distance
    double start_hive_cm = 35.0;      // the robot starts at home, this far in front of the hive's centre, facing away
    double us_ahead_cm = 9.0;         // the ultrasonic, ahead of the axle
    double hive_beyond_echo_cm = 7.5; // the hive's centre beyond the face that echoes (half its 15 cm side)
    double gyro_scale_cw = 1.0;       // the gyro's reading over a true clockwise turn, from its calibration (docs/ev3.md) ...
    double gyro_scale_ccw = 1.0;      // ... and counter-clockwise
    double fix_range_cm = 150.0;      // an echo nearer than this places the hive again ...
    double fix_gate_cm = 50.0;        // ... if within this (plus the cone's width there) of the estimate
    double us_half_angle_deg = 10.0;  // the ultrasonic's cone (its datasheet; the simulator's RobotSpec has its own)
    double jaws_ahead_cm = 12.0;      // the jaws' middle, ahead of the axle
    double at_home_cm = 56.0;         // at_home: the estimate puts the jaws this close to the hive's centre (docs/fixed-chart.md change 26: 50, 56 and 62 measured)
    double homing_gain = 40.0;        // homing: wheel power difference per radian of bearing to the hive
    double homing_turn_deg = 45.0;    // ... a bearing wider than this turns in place first
    double far_lost_s = 1.5;          // FarFollow: white under the far sensor this long, the line is lost: straight on until it is met again

    // Run-time assurance (docs/assurance.md): fair-return's bounded form. A way
    // home sees the hive within this long of its first tick on the line (or
    // homing): once round the longest line of the shipped spaces (2.4 x 1.6 m,
    // 8 m) at half the straight speed (power 30 is 15 cm/s; the follower's
    // gain slows one wheel), 107 s, rounded up.
    double fair_return_s = 120.0;

    std::uint64_t seed = 1; // wandering and turn-direction randomness
};

} // namespace forager
