#include "falsify/evaluate.hpp"

#include <limits>

namespace forager::falsify {

sim::MissionOptions mission_options(const sim::Scenario& sc, const std::string& chart) {
    sim::MissionOptions mo;
    mo.chart = chart;
    mo.duration_s = sc.duration_s;
    mo.faults = sc.faults;
    return mo;
}

Outcome evaluate(const std::string& text, const std::string& name, const RunSettings& rs, const sim::MissionOptions* extra) {
    Outcome o;
    sim::Scenario sc;
    try {
        sc = sim::parse_scenario(text, name);
    } catch (const sim::ScenarioError& e) {
        o.valid = false;
        o.error = e.what();
        o.score = std::numeric_limits<double>::infinity();
        return o;
    }
    sim::MissionOptions mo = mission_options(sc, rs.chart);
    if (extra != nullptr) {
        mo.trace_csv = extra->trace_csv;
        mo.record_every_s = extra->record_every_s;
        mo.keep_predicates = extra->keep_predicates;
    }
    o.result = sim::run_mission(sc.arena, sc.params, sc.robot, mo);
    o.score = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rs.properties.size(); ++i) {
        const double m = property_margin(rs.properties[i], o.result, *rs.graph);
        if (m < o.score) o.score = m;
        if (m < 0 && o.violated < 0) o.violated = static_cast<int>(i);
    }
    return o;
}

} // namespace forager::falsify
