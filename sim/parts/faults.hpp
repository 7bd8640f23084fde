#pragma once
// Fault injection (MissionOptions::faults): the part of the mission loop that
// sits between the world and the controller, on the readings going up and the
// motor command coming down.
#include <cstdint>

#include "core/readings.hpp"
#include "core/rng.hpp"
#include "sim/mission.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

// The robot with the faults that change what it is: noisier sensors, a battery
// that starts lower.
RobotSpec faulty_robot(const RobotSpec& robot, const Faults& f);

class FaultInjector {
public:
    FaultInjector(const Faults& f, std::uint64_t seed);
    // What the controller reads on this tick instead of `r`.
    Readings sense(Readings r, double t);
    // What the wheels get instead of `cmd`.
    MotorCommand command(const MotorCommand& cmd) const;

private:
    Faults faults_;
    Rng rng_;                    // its own stream: faults off leaves every other draw as it was
    Readings previous_;          // what a dropped tick sees again
    bool have_previous_ = false; // no tick before the first to repeat
};

} // namespace forager::sim
