#include "sim/parts/deliveries.hpp"

namespace forager::sim {

Deliveries::Deliveries(const Arena& arena, const World& world, MissionResult& res) : arena_(arena) {
    for (std::size_t i = 0; i < world.object_count(); ++i)
        if (in_home_area(arena, world.object(i))) home_.insert(static_cast<int>(i));
    at_home_before_ = home_.size();
    res.objects = static_cast<int>(world.object_count() - home_.size());
}

bool Deliveries::on_step(const Step& step, MissionResult& res) {
    const int held = step.world.held_object();
    if (held >= 0 && held_before_ < 0) res.recording.events.push_back({step.t, step.pose.x, step.pose.y, "grasp"});
    if (held < 0 && held_before_ >= 0) {
        res.recording.events.push_back({step.t, step.pose.x, step.pose.y, "release"});
        // A release inside the home area delivers (once per object); anywhere else it takes the object out.
        if (in_home_area(arena_, step.world.object(static_cast<std::size_t>(held_before_)))) {
            if (home_.insert(held_before_).second) {
                res.collection_s.push_back(step.t - last_delivery_s_);
                last_delivery_s_ = step.t;
            }
        } else {
            home_.erase(held_before_);
        }
    }
    held_before_ = held;
    return home_.size() == step.world.object_count(); // mission complete
}

void Deliveries::on_end(MissionResult& res) {
    res.delivered = static_cast<int>(home_.size()) - static_cast<int>(at_home_before_);
}

} // namespace forager::sim
