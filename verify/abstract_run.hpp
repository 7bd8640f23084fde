#pragma once
// A physical mission's per-tick predicates replayed through the checker's
// model of the chart, to tell a failure of the chart's logic (the run breaks a
// check: the checker's counterexample shows it too) from a world that broke
// one of the checker's assumptions and from a purely physical failure
// (geometry, sensing, strategy: the chart did what was checked).
#include <cstddef>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/chart.hpp"
#include "verify/checks.hpp"
#include "verify/explore.hpp"
#include "verify/model.hpp"
#include "verify/trace.hpp"

namespace forager::verify {

enum class FailureClass { ChartLogic, Assumption, Physical };
const char* class_name(FailureClass c); // "chart-logic", "assumption", "physical"

struct AbstractVerdict {
    FailureClass cls = FailureClass::Physical;
    std::string check;    // chart-logic: the check broken; assumption: the assumption the world broke; physical: ""
    std::string summary;  // one line: what the abstract run shows
    Trace counterexample; // chart-logic: the checker's counterexample for `check` (replayable), else empty
    long tick = -1;       // the tick (index into the sequence) where it showed, -1 if none
};

// The mission properties (the simulator's monitors), in the order docs/verification.md lists them.
const std::vector<std::string>& physical_properties();
// The checks whose failure a failed `property` can be (empty for "no-loss"); throws
// std::invalid_argument for a property not in physical_properties().
const std::vector<std::string>& checks_explaining(const std::string& property);
// Which physical property would show a failed check ("" when none does: unreachable,
// conflict, inv.rest-at-home). The inverse of checks_explaining.
std::string property_showing(const std::string& check);
// The first per-tick assumption of assumptions() that v breaks while a leaf running
// `phase` is active and the environment remembers `e`; "" if v is admissible.
std::string broken_assumption(const Env& e, Phase phase, Predicates v);

// The checker's model of one chart, built once (explored graph and report) and
// asked about many runs. classify() is const and allocates its own chart: safe
// to call from several threads at once.
class AbstractModel {
public:
    explicit AbstractModel(const Chart& chart);
    AbstractModel(const AbstractModel&) = delete;
    AbstractModel& operator=(const AbstractModel&) = delete;

    // `property` failed at tick `failure_tick` of `ticks` (one Predicates per control
    // tick from the start); the `window` ticks ending there are the failure's window.
    // Throws std::invalid_argument for an unknown property or a failure tick past the run.
    AbstractVerdict classify(const std::vector<Predicates>& ticks, std::size_t failure_tick, std::size_t window,
                             const std::string& property) const;

    const Report& report() const { return report_; }
    const Graph& graph() const { return graph_; }
    const ChartFacts& facts() const { return facts_; }
    // The explored node (leaf, env), -1 if the checker never reached it.
    int node_of(int leaf, const Env& e) const;

private:
    std::unique_ptr<Chart> chart_; // restarted copy: facts_ refers to its graph
    ChartFacts facts_;
    Graph graph_;
    Report report_;
    std::unordered_map<std::uint32_t, int> index_; // (leaf, env bits) -> node
};

// One-shot form: builds the model (explores and checks the chart) for a single run.
AbstractVerdict classify_run(const Chart& chart, const std::vector<Predicates>& ticks, std::size_t failure_tick,
                             std::size_t window, const std::string& property);

} // namespace forager::verify
