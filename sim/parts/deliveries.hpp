#pragma once
// Delivery accounting: which objects are at home, the time of each delivery
// (Table 2's per-object times), the grasp and release events, and the end of
// the mission when every object is home.
#include <set>

#include "sim/parts/part.hpp"

namespace forager::sim {

class Deliveries : public MissionPart {
public:
    // Objects that start at home are there already: the mission is to bring the others.
    Deliveries(const Arena& arena, const World& world, MissionResult& res);
    bool on_step(const Step& step, MissionResult& res) override;
    void on_end(MissionResult& res) override;

    bool at_home(int object) const { return home_.count(object) > 0; }
    std::size_t home_count() const { return home_.size(); }
    double last_delivery_s() const { return last_delivery_s_; }

private:
    const Arena& arena_;
    std::set<int> home_;            // objects inside the home area, released there or there from the start
    std::size_t at_home_before_;    // how many started there
    double last_delivery_s_ = 0;    // when the last new object was released at home (0: none yet)
    int held_before_ = -1;          // the object held after the previous step
};

} // namespace forager::sim
