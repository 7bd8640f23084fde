#include "sim/parts/recorder.hpp"

namespace forager::sim {

Recorder::Recorder(const Arena& arena, double every_s, MissionResult& res) : every_s_(every_s) {
    if (every_s_ > 0) res.recording.arena = arena;
}

void Recorder::on_tick(const Tick& tick, MissionResult& res) {
    if (every_s_ <= 0 || tick.t + 1e-9 < next_) return;
    next_ += every_s_;
    const Readings& r = tick.readings;
    Frame f;
    f.t = tick.t;
    f.x = tick.pose.x;
    f.y = tick.pose.y;
    f.heading = tick.pose.heading;
    f.state = res.recording.state_index(tick.controller.state_path());
    f.held = tick.world.held_object();
    f.floor_light = r.floor_light;
    f.gripper_light = r.gripper_light;
    f.ultrasonic_cm = r.ultrasonic_cm;
    f.battery_mv = r.battery_mv;
    f.touch = r.touch;
    f.predicates = tick.controller.predicates();
    f.left = tick.command.left;
    f.right = tick.command.right;
    f.gripper = tick.command.gripper;
    f.row = tick.controller.last_row();
    f.fired = tick.controller.fired_row() >= 0;
    res.recording.frames.push_back(f);
    for (std::size_t i = 0; i < tick.world.object_count(); ++i) {
        res.recording.objects.push_back(tick.world.object(i).x);
        res.recording.objects.push_back(tick.world.object(i).y);
    }
}

void finish_recording(MissionResult& res, double every_s) {
    for (const auto& f : res.failures) res.recording.events.push_back({f.t, f.x, f.y, f.kind});
    for (const auto& b : res.broken) res.recording.events.push_back({b.t, b.x, b.y, monitor_event(b.monitor)});
    if (every_s <= 0) res.recording = Recording{};
}

} // namespace forager::sim
