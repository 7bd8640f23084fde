#pragma once
// re-collected: the robot grasped an object that was already at home (a
// delivered one, or one that started there). Reported at every such grasp.
#include "sim/parts/deliveries.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

class RecollectedMonitor : public Monitor {
public:
    explicit RecollectedMonitor(const Deliveries& deliveries) : Monitor("re-collected"), deliveries_(deliveries) {}
    bool on_step(const Step& step, MissionResult& res) override;

private:
    const Deliveries& deliveries_; // which objects are at home
    int held_before_ = -1;         // the object held after the previous step
};

} // namespace forager::sim
