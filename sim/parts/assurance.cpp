#include "sim/parts/assurance.hpp"

namespace forager::sim {

Assurance::Assurance(const Controller& controller, double control_dt)
    : monitors_(controller.chart().graph(), controller.params(), spec::bounds_of(controller.params(), control_dt)),
      seen_(monitors_.list().size(), false) {}

void Assurance::on_tick(const Tick& tick, MissionResult& res) {
    fired_.clear();
    fired_now_.clear();
    const Controller& c = tick.controller;
    monitors_.observe(tick.t, c.predicates(), c.fired_row(), c.chart().active().leaf(), fired_);
    for (const spec::Violation& v : fired_) {
        const spec::MonitorInfo& m = monitors_.list()[v.monitor];
        fired_now_ += (fired_now_.empty() ? "" : " ") + m.name;
        if (seen_[v.monitor]) continue;
        seen_[v.monitor] = true;
        res.broken.push_back({m.name, spec::kind_name(m.kind), v.t, tick.pose.x, tick.pose.y, v.what});
    }
}

} // namespace forager::sim
