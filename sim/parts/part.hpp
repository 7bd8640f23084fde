#pragma once
// A part of the mission loop (sim/mission.cpp), as ARGoS keeps loop functions
// apart from the controller: the loop steps the world and the controller and
// calls every part's hooks; each part keeps its own state and writes its share
// of the MissionResult. Parts are called in the order the loop holds them.
#include "core/controller.hpp"
#include "core/readings.hpp"
#include "sim/mission.hpp"
#include "sim/world.hpp"

namespace forager::sim {

// What a part sees on a control tick, after the controller has run.
struct Tick {
    double t = 0;                     // simulated seconds
    const Readings& readings;         // what the controller read (faults applied)
    const Controller& controller;     // its state path, predicates and clocks after the tick
    const MotorCommand& command;      // what it asked for (before motor faults)
    Pose pose;                        // the robot where it sensed
    const World& world;
};

// What a part sees after one physics step.
struct Step {
    double t = 0;        // simulated seconds, the step done
    Pose pose;           // the robot after the step
    const World& world;
};

class MissionPart {
public:
    virtual ~MissionPart() = default;
    // Once per control tick (50 Hz by default).
    virtual void on_tick(const Tick&, MissionResult&) {}
    // Once per physics step (60 Hz by default); true ends the mission after this step.
    virtual bool on_step(const Step&, MissionResult&) { return false; }
    // Once, when the mission has ended, in the loop's order.
    virtual void on_end(MissionResult&) {}
};

// A mission property watched over the whole run (escaped, stuck, ...): it
// sees every tick or step and reports a violation as a Failure of its kind,
// with when, where and why (each monitor says whether once or every time).
class Monitor : public MissionPart {
public:
    explicit Monitor(const char* kind) : kind_(kind) {}
    const char* kind() const { return kind_; }

protected:
    void report(MissionResult& res, double t, Pose at, std::string why = "") const {
        res.failures.push_back({kind_, t, at.x, at.y, std::move(why)});
    }

private:
    const char* kind_; // the Failure::kind it reports
};

} // namespace forager::sim
