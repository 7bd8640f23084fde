#pragma once
// released-away: the gripper let go of an object outside the home area (the
// object is then no longer home). Reported at every such release.
// Its margin, `released-at-home`: at each release, (home_radius - the object's
// distance from the hive's centre) / home_radius; 1 when nothing is released.
#include "sim/parts/part.hpp"

namespace forager::sim {

class ReleasedAtHomeMonitor : public Monitor {
public:
    explicit ReleasedAtHomeMonitor(const Arena& arena)
        : Monitor("released-away", "released-at-home", "no object released"), arena_(arena) {}
    bool on_step(const Step& step, MissionResult& res) override;

private:
    const Arena& arena_;
    int held_before_ = -1; // the object held after the previous step
};

} // namespace forager::sim
