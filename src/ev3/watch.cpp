#include "ev3/watch.hpp"

#include <cstdio>

#include "statecharts/charts.hpp"

namespace forager::ev3 {

Watch::Watch(const Controller& controller, double tick_s, OnViolation policy)
    : monitors_(controller.chart().graph(), controller.params(), spec::bounds_of(controller.params(), tick_s)),
      policy_(policy), said_(monitors_.list().size(), false) {}

MotorCommand Watch::check(Controller& controller, const Readings& r, double t, const MotorCommand& cmd, std::string& names) {
    names.clear();
    if (fell_back_) return cmd;
    out_.clear();
    monitors_.observe(t, controller.predicates(), controller.fired_row(), controller.chart().active().leaf(), out_);
    if (out_.empty()) return cmd;
    for (const spec::Violation& v : out_) {
        const spec::MonitorInfo& m = monitors_.list()[v.monitor];
        names += (names.empty() ? "" : " ") + m.name;
        ++violations_;
        if (said_[v.monitor]) continue;
        said_[v.monitor] = true;
        std::fprintf(stderr, "forager-ev3: monitor %s (%s) at %.2f s: %s\n", m.name.c_str(), spec::kind_name(m.kind), v.t,
                     v.what.c_str());
    }
    if (policy_ == OnViolation::log) return cmd;
    fell_back_ = true;
    names += " fallback";
    std::fprintf(stderr, "forager-ev3: switching to the fallback chart safe-stop at %.2f s (docs/assurance.md)\n", t);
    return controller.switch_chart(make_safe_stop_chart(), r, t);
}

} // namespace forager::ev3
