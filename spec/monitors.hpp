#pragma once
// The run-time monitors (docs/assurance.md): what `forager check` proves and
// what it assumes, watched on every control tick of a real run, on the brick
// (forager-ev3) and in the simulator. Each monitor is made from the definition
// the checker uses, never restated:
//   - invariants: spec/invariants.hpp, on the tick as a spec::Step;
//   - requirements: spec/requirements.hpp, ResolvedRequirement::broken;
//   - the per-tick assumptions: Assumption::broken over spec::Env, which the
//     monitors carry forward with next_env as the explorer does;
//   - the liveness assumptions, which no finite run can break, in bounded
//     forms with their bounds (Bounds): fair-timers, fair-return and
//     object-kept; frozen-world (livelock's premise) is watched as the
//     livelock check defines a trap.
// sensors-free constrains nothing and has no monitor.
#include <cstddef>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/params.hpp"
#include "spec/environment.hpp"
#include "spec/requirements.hpp"
#include "spec/step.hpp"

namespace forager::spec {

enum class MonitorKind : std::uint8_t { invariant, requirement, assumption };
const char* kind_name(MonitorKind k); // "invariant", "requirement", "assumption"

struct MonitorInfo {
    std::string name;    // the check's, requirement's or assumption's own name: "inv.rest-at-home", "search.avoid-edge", "object-kept"
    MonitorKind kind;
    std::string watches; // one line: what it watches, with its bound where it has one
};

struct Violation {
    std::size_t monitor = 0; // index into Monitors::list()
    long tick = 0;           // the tick (0: the first observed)
    double t = 0;            // controller seconds
    std::string what;        // one line: what happened
};

// The bounds of the liveness assumptions' run-time forms.
struct Bounds {
    double tick_s = 0.02;         // the control period: a timer elapses by its length plus one tick
    double fair_return_s = Params{}.fair_return_s; // the one default, Params'; bounds_of takes a run's own
};
Bounds bounds_of(const Params& p, double tick_s);

class Monitors {
public:
    // Throws std::invalid_argument on a requirement the chart cannot resolve.
    Monitors(const ChartGraph& g, const Params& p, const Bounds& b);

    // One control tick: `v` was fed to the chart at controller time t, `row`
    // fired (-1: none) and `after` is the active leaf now. The leaf before is
    // the last tick's `after` (the chart's initial leaf on the first tick).
    // Appends every monitor that fires on this tick to `out`, in list() order.
    void observe(double t, Predicates v, int row, int after, std::vector<Violation>& out);

    // Places the monitors at a configuration of the checker's graph: leaf
    // active, the environment remembering `env`; the next tick is as a first
    // one (the clocks start there). What the agreement test
    // (tests/spec/monitors_test.cpp) steps from.
    void restore(int leaf, const Env& env);

    const std::vector<MonitorInfo>& list() const { return list_; }
    // The index in list() of the monitor named `name`; throws std::out_of_range.
    std::size_t index_of(const std::string& name) const;

private:
    struct Req {
        const Requirement* req;
        ResolvedRequirement resolved;
    };
    void per_tick(const Step& s, std::vector<Violation>& out) const;
    void bounded(const Step& s, const Env& next, double t, std::vector<Violation>& out);
    void fire(std::size_t monitor, std::string what, std::vector<Violation>& out) const;

    const ChartGraph& g_;
    Params params_;
    Bounds bounds_;
    std::vector<MonitorInfo> list_;
    std::vector<Req> reqs_;
    std::vector<const Assumption*> per_tick_assumptions_;
    std::size_t first_req_ = 0, first_assumption_ = 0, fair_timers_ = 0, fair_return_ = 0, object_kept_ = 0, frozen_ = 0;

    // What the monitors remember between ticks.
    long tick_ = -1;
    double now_ = 0;
    int leaf_;                    // the active leaf
    Env env_;                     // the explorer's environment model, carried forward
    double entered_t_ = 0;        // when the leaf was (re-)entered
    double work_start_t_ = 0;     // when the work clock (re)started
    bool timer_reported_ = false, work_reported_ = false;
    double return_since_ = -1;    // the way home's first tick on the line or homing; -1: not on one
    bool return_reported_ = false;
    // frozen-world: the configurations (leaf, environment bits) of the
    // transitions fired on consecutive ticks ...
    struct Node {
        int leaf;
        std::uint8_t env;
        bool operator==(const Node& o) const { return leaf == o.leaf && env == o.env; }
    };
    std::vector<Node> chain_;
    std::uint16_t chain_sensors_ = 0; // ... under these sensors
};

} // namespace forager::spec
