#pragma once
// Run-time assurance on the brick (docs/assurance.md): the monitors of
// spec/monitors.hpp on every tick, each violation named on stderr (a
// monitor's first) and in the trace (every tick's), and, on the first one,
// the switch to the checked fallback chart `safe-stop` (Simplex: the simple
// verified controller takes over when the complex one leaves what its proof
// assumed). After the switch the monitors rest: the fallback reads no sensor.
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "spec/monitors.hpp"

namespace forager::ev3 {

// What a violation does: switch to the fallback (the default), or only say it.
enum class OnViolation { fallback, log };

class Watch {
public:
    Watch(const Controller& controller, double tick_s, OnViolation policy);

    // After controller.tick(r, t) returned `cmd`: runs the monitors and returns
    // the command to drive (the fallback's on the tick it takes over);
    // `names` gets this tick's monitors, and "fallback" on that tick.
    MotorCommand check(Controller& controller, const Readings& r, double t, const MotorCommand& cmd, std::string& names);

    bool fell_back() const { return fell_back_; }
    long violations() const { return violations_; } // ticks x monitors that fired

private:
    spec::Monitors monitors_;
    OnViolation policy_;
    std::vector<bool> said_;           // [monitor]: on stderr already
    std::vector<spec::Violation> out_; // this tick's, reused
    bool fell_back_ = false;
    long violations_ = 0;
};

} // namespace forager::ev3
