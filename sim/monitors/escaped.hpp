#pragma once
// escaped: the robot wholly outside the line for MissionOptions::escape_grace_s.
// An edge follower that overshoots a 2 cm line head-on swings out and back
// within a second; leaving the area is staying out. Ends the mission.
#include "sim/parts/part.hpp"

namespace forager::sim {

class EscapedMonitor : public Monitor {
public:
    explicit EscapedMonitor(double grace_s) : Monitor("escaped"), grace_s_(grace_s) {}
    bool on_step(const Step& step, MissionResult& res) override;

private:
    double grace_s_;            // how long outside counts as gone
    double outside_since_ = -1; // when the robot was last seen leaving the area (-1: inside)
};

} // namespace forager::sim
