#pragma once
// Table 1, general level: Wandering, Edge Following, Rest, Avoid Edges, Avoid
// Obstacle, Scan for Hive, built from the basic behaviors (section 2).
#include "core/params.hpp"
#include "core/phase.hpp"
#include "core/readings.hpp"
#include "core/rng.hpp"

namespace forager::general {

// Random left and right motor power (the paper's final wandering strategy),
// drawn again every wander_period_s.
struct Wandering {
    Rng rng;
    double next_draw_s = 0.0;
    bool drawn = false;
    int left = 0;
    int right = 0;
    MotorCommand act(double now_s, const Params& p);
};

// Proportional line following on the floor light: speed 30, gain 0.7. The
// robot follows the line's left edge: darker than the target steers left.
MotorCommand edge_following(double floor_light, const Params& p);
// The mirror image: the line kept on the robot's left (leaving home the way it came).
MotorCommand edge_following_line_left(double floor_light, const Params& p);

MotorCommand rest();

// Avoid Edges and Avoid Obstacle share the paper's mechanism: back off for
// backoff_s, then turn left or right (drawn at random) for turn_s.
struct Avoid {
    const char* name = "Avoid";
    Rng rng;
    bool turn_left = true;
    void begin_turn() { turn_left = rng.coin(); }
    MotorCommand act(Phase phase, const Params& p) const;
};

// Straight until the black line, then Edge Following (until the chart sees the hive).
MotorCommand scan_for_hive(Phase phase, const Readings& r, const Params& p);

} // namespace forager::general
