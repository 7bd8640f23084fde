#pragma once
// Run-time assurance in the simulator (docs/assurance.md): the monitors
// forager-ev3 runs (spec/monitors.hpp), on every control tick of a mission.
// The simulator only records; the brick also acts. MissionResult::broken
// holds each monitor's first violation, in the order they happened: the
// measured distance between what `forager check` proves and what happens.
#include <vector>

#include "sim/parts/part.hpp"
#include "spec/monitors.hpp"

namespace forager::sim {

class Assurance : public MissionPart {
public:
    Assurance(const Controller& controller, double control_dt);
    void on_tick(const Tick& tick, MissionResult& res) override;
    // The monitors that fired on the last tick, space-separated ("" for none): the trace's column.
    const std::string& fired_now() const { return fired_now_; }

private:
    spec::Monitors monitors_;
    std::vector<bool> seen_;              // [monitor]: reported already
    std::vector<spec::Violation> fired_;  // this tick's, reused
    std::string fired_now_;               // ... their names
};

} // namespace forager::sim
