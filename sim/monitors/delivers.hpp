#pragma once
// undelivered: the mission ended (time up, or the robot escaped) with objects
// away from home. Reported once, at the end.
// Its margin, `delivers`: when every object is home at the end T (the mission
// ends as soon as they are), the share of the time left, (duration - T) /
// duration; otherwise minus the share of objects not home.
#include "sim/parts/deliveries.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

class DeliversMonitor : public Monitor {
public:
    DeliversMonitor(const Deliveries& deliveries, double duration_s)
        : Monitor("undelivered", "delivers"), deliveries_(deliveries), duration_s_(duration_s) {}
    bool on_step(const Step& step, MissionResult& res) override;

private:
    void finish(MissionResult& res) override;

    const Deliveries& deliveries_; // which objects are home
    double duration_s_;            // MissionOptions::duration_s
    double end_t_ = 0;             // the last step's time
    Pose end_pose_;                // and the robot there
    std::size_t objects_ = 0;      // how many objects the world holds
};

} // namespace forager::sim
