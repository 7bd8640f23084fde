#pragma once
// lost: an object that ends the mission wholly outside the line's outer edge,
// over the line on the dark floor, where the robot that avoids the line never
// fetches it. Reported at the end, once per such object, with the time it
// last went out. (Objects go wholly over the line and back all the time: the
// robot pushes one ahead of it onto the line, backs off, and fetches it on a
// later pass; only the end says it is lost.) Objects at home (Deliveries) are
// delivered wherever they lie: the home area straddles the line, and the pile
// at the hive spreads over it.
// Its margin, `no-loss`: over the objects not home at the end, the smallest (how far
// its centre is inside the outer edge + its radius) / its diameter: 0 just
// wholly out, 1 once it is wholly inside.
#include <vector>

#include "sim/parts/deliveries.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

class NoLossMonitor : public Monitor {
public:
    NoLossMonitor(const Arena& arena, const Deliveries& deliveries)
        : Monitor("lost", "no-loss", "every object ends home or wholly inside the line's outer edge"), arena_(arena),
          deliveries_(deliveries) {}
    bool on_step(const Step& step, MissionResult& res) override;

private:
    void finish(MissionResult& res) override;
    double value(Vec p) const; // the margin of an object at p

    const Arena& arena_;
    const Deliveries& deliveries_;   // which objects are home
    double end_t_ = 0;               // the last step's time
    std::vector<Vec> at_;            // per object: where it is after the last step
    std::vector<double> out_since_;  // per object: when it last went wholly out (-1: it is not)
};

} // namespace forager::sim
