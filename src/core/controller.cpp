#include "core/controller.hpp"

#include <stdexcept>

namespace forager {

Controller::Controller(std::unique_ptr<Chart> chart, const Params& params)
    : chart_(std::move(chart)), params_(params), behaviors_(advanced::Behaviors::seeded(params.seed)),
      odometry_(params), leaf_(chart_->active().leaf()) {}

Controller::Controller(const Controller& o)
    : chart_(o.chart_->clone()), params_(o.params_), behaviors_(o.behaviors_), odometry_(o.odometry_), started_(o.started_),
      phase_start_s_(o.phase_start_s_), work_start_s_(o.work_start_s_), clocks_(o.clocks_),
      predicates_(o.predicates_), last_row_(o.last_row_), fired_row_(o.fired_row_), leaf_(o.leaf_) {}

const StateInfo& Controller::leaf() const {
    return chart_->graph().states[static_cast<std::size_t>(leaf_)];
}

const std::string& Controller::state_path() const { return leaf().path; }

std::string Controller::last_negotiator() const {
    if (last_row_ < 0) return "";
    return chart_->graph().rows[static_cast<std::size_t>(last_row_)].negotiator;
}

const char* Controller::behavior() const { return behaviors_.behavior(leaf().advanced, leaf().phase); }

MotorCommand Controller::switch_chart(std::unique_ptr<Chart> fallback, const Readings& r, double now_s) {
    chart_ = std::move(fallback);
    chart_->restart();
    leaf_ = chart_->active().leaf();
    last_row_ = fired_row_ = -1;
    phase_start_s_ = now_s;
    behaviors_.enter(leaf().advanced, leaf().phase, predicates_);
    return behaviors_.act(leaf().advanced, leaf().phase, r, now_s, params_);
}

MotorCommand Controller::tick(const Readings& r, double now_s) {
    if (auto bad = invalid_reading(r)) throw std::invalid_argument(*bad);
    if (!started_) {
        started_ = true;
        phase_start_s_ = work_start_s_ = now_s;
    }
    const StateInfo& before = leaf();
    clocks_.phase = before.phase;
    clocks_.phase_s = now_s - phase_start_s_;
    clocks_.work_s = now_s - work_start_s_;
    odometry_.update(r);
    odometry_.heard_echo(r.ultrasonic_cm);
    behaviors_.home = odometry_.homeward();
    clocks_.hive_cm = odometry_.jaws_to_hive_cm();
    predicates_ = sense(r, clocks_, params_);
    clocks_.battery_was_low = predicates_[Pred::batt_low];

    const int row = chart_->step(predicates_);
    fired_row_ = row;
    if (row >= 0) {
        last_row_ = row;
        const bool was_resting = before.phase == Phase::Rest;
        leaf_ = chart_->active().leaf();
        // A rest that ends starts the next five minutes of work.
        if (was_resting && leaf().phase != Phase::Rest) work_start_s_ = now_s;
        phase_start_s_ = now_s; // every transition (re-)enters a leaf
        // Stopped for the hive: its echo places it again (path integration's landmark).
        if (leaf().delivers && !before.delivers) {
            odometry_.saw_hive_ahead(r.ultrasonic_cm);
            behaviors_.home = odometry_.homeward();
        }
        behaviors_.enter(leaf().advanced, leaf().phase, predicates_);
    }
    return behaviors_.act(leaf().advanced, leaf().phase, r, now_s, params_);
}

} // namespace forager
