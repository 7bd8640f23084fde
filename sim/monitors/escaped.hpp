#pragma once
// escaped: the robot wholly outside the line for MissionOptions::escape_grace_s.
// An edge follower that overshoots a 2 cm line head-on swings out and back
// within a second; leaving the area is staying out. Ends the mission.
// Its margin, `inside`: on each physics step d = how far the most-inside corner
// of the body is inside the line's outer edge (negative: wholly outside), and
// the property's value is the largest d over the last escape_grace_s, divided
// by the robot's length: negative exactly when the robot stayed out that long.
#include <deque>
#include <limits>
#include <utility>

#include "sim/parts/part.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

// How far the box (centre `at`, half extents hl along the heading, hw across)
// reaches into the rectangle of half sides half_w, half_h round the origin:
// the largest inward distance of its corners (negative: every corner outside).
double corner_depth(Pose at, double hl, double hw, double half_w, double half_h);

class EscapedMonitor : public Monitor {
public:
    EscapedMonitor(double grace_s, const Arena& arena, const RobotSpec& robot);
    bool on_step(const Step& step, MissionResult& res) override;

private:
    double grace_s_;            // how long outside counts as gone
    double half_w_, half_h_;    // the rectangle of the line's outer edge that World::escaped tests
    double half_l_, half_b_;    // the robot's body: half its length, half its width
    double outside_since_ = -1; // when the robot was last seen leaving the area (-1: inside)
    // Where the robot was when depth_ was computed (NaN: equal to no pose), and corner_depth there.
    Pose depth_at_{std::numeric_limits<double>::quiet_NaN(), 0, 0};
    double depth_ = 0; // corner_depth at depth_at_
    std::deque<double> window_; // step times from the window's start on: the latest t0 with t - t0 >= grace
    std::deque<std::pair<double, double>> maxima_; // (t, d) of the window, d decreasing: its largest d first
};

} // namespace forager::sim
