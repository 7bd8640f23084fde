#pragma once
// The checker's model of a chart and its world: the environment's
// assumptions (spec/environment.hpp) and the facts about a chart's graph the
// checks need.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/phase.hpp"
#include "core/predicates.hpp"
#include "core/chart.hpp"
#include "spec/environment.hpp"

namespace forager::verify {

// The environment model is spec's (spec/environment.hpp), shared with the
// run-time monitors; the checker names it as its own.
using spec::Assumption;
using spec::Env;
using spec::admissible;
using spec::assumptions;
using spec::finds_hive;
using spec::kSensors;
using spec::next_env;
using spec::sensor_bits;
using spec::sensor_names;
using spec::sensors_agree;

// Facts about a chart's graph the checks need, computed once.
struct ChartFacts {
    explicit ChartFacts(const ChartGraph& graph);
    const ChartGraph& g;
    // [leaf][level]: the rows of the machine at that level whose source is active.
    std::vector<std::vector<std::vector<int>>> rows_by_level;
    std::vector<bool> heads_home;  // [state]: it or an enclosing state is a way home
    std::vector<int> entry_leaf;   // [state]: the leaf entering it starts in
    std::vector<bool> progress;    // [row]: leaves home to search (from ExitHome or Night), or starts a delivery (into Release)

    Phase phase(int state) const { return g.states[static_cast<std::size_t>(state)].phase; }
    AdvancedBehavior advanced(int state) const { return g.states[static_cast<std::size_t>(state)].advanced; }
    const std::string& path(int state) const { return g.states[static_cast<std::size_t>(state)].path; }
};

} // namespace forager::verify
