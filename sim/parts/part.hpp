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
// A property's monitor also keeps its Margin: the running minimum of a signed,
// scaled value (at most 1), from the same computation as its failures, so the
// margin is negative exactly when the monitor has reported (docs/simulator.md).
class Monitor : public MissionPart {
public:
    // `property`: the margin it keeps (nullptr: an event monitor, no margin);
    // `why_fine`: the margin's why while nothing lowers it below 1.
    explicit Monitor(const char* kind, const char* property = nullptr, const char* why_fine = "");
    const char* kind() const { return kind_; }
    // Runs finish(), then writes the margin into its place in res.margins.
    void on_end(MissionResult& res) final;

protected:
    // End-of-mission checks (delivers, battery-home), before the margin is written.
    virtual void finish(MissionResult&) {}
    // A new value of the property: kept when below the running minimum (why() is called only then).
    // `since` (< 0: t) is when what it measures began (Margin::since).
    template <class Why>
    void observe(double value, double t, Vec at, Why&& why, double since = -1) {
        if (value >= margin_.value) return;
        margin_.value = value;
        margin_.t = t;
        margin_.since = since < 0 ? t : since;
        margin_.x = at.x;
        margin_.y = at.y;
        margin_.why = why();
    }
    void report(MissionResult& res, double t, Pose at, std::string why = "") { report(res, t, Vec{at.x, at.y}, std::move(why)); }
    void report(MissionResult& res, double t, Vec at, std::string why = "");

private:
    const char* kind_;     // the Failure::kind it reports
    const char* property_; // the Margin::property it keeps (nullptr: none)
    Margin margin_;        // the running minimum
    int failures_ = 0;     // failures reported so far
    Failure first_;        // the first of them: the margin's when and where if its minimum was not below 0
};
} // namespace forager::sim
