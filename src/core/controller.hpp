#pragma once
// The controller: readings -> predicates -> chart -> behaviors -> motor powers.
// It owns the timers (the chart only sees "backoff elapsed", "work over", ...)
// and the behaviors' state. The simulator and forager-ev3 both run this class.
#include <memory>
#include <string>

#include "core/behaviors/advanced.hpp"
#include "core/params.hpp"
#include "core/predicates.hpp"
#include "core/readings.hpp"
#include "core/chart.hpp"
#include "core/dead_reckoning.hpp"

namespace forager {

class Controller {
public:
    Controller(std::unique_ptr<Chart> chart, const Params& params);
    Controller(const Controller& other);
    Controller& operator=(const Controller&) = delete;

    // One control tick at monotonic time now_s. Throws std::invalid_argument
    // naming the reading if one is NaN or out of range.
    MotorCommand tick(const Readings& r, double now_s);

    // Hands control to `fallback` (run-time assurance, docs/assurance.md):
    // from now on it is the chart, entered at its initial leaf at now_s, and
    // the returned command is its leaf's for the readings of this tick.
    MotorCommand switch_chart(std::unique_ptr<Chart> fallback, const Readings& r, double now_s);

    const Chart& chart() const { return *chart_; }
    const Params& params() const { return params_; }
    // "Night/Return/EdgeFollow"
    const std::string& state_path() const;
    // The row that fired last (-1 before any), its negotiator ("" if it is a
    // sequencing row) and its guard as written.
    int last_row() const { return last_row_; }
    // The row that fired on the last tick (-1 if none did): physical row coverage.
    int fired_row() const { return fired_row_; }
    std::string last_negotiator() const;
    // What ran on the last tick, e.g. "Avoid Obstacle".
    const char* behavior() const;
    Predicates predicates() const { return predicates_; }
    const Clocks& clocks() const { return clocks_; }
    const DeadReckoning& dead_reckoning() const { return odometry_; }

private:
    const StateInfo& leaf() const;

    std::unique_ptr<Chart> chart_;
    Params params_;
    advanced::Behaviors behaviors_;
    DeadReckoning odometry_;
    bool started_ = false;
    double phase_start_s_ = 0.0;
    double work_start_s_ = 0.0;
    Clocks clocks_;
    Predicates predicates_;
    int last_row_ = -1;
    int fired_row_ = -1; // the row of the last tick (-1: none fired)
    int leaf_ = -1;
};

} // namespace forager
