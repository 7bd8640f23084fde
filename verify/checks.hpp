#pragma once
// forager's checks of a compiled chart. Each has a name, a verdict and, when
// violated, findings with a shortest counterexample (breadth-first).
#include <string>
#include <vector>

#include "verify/check_result.hpp"
#include "verify/requirements.hpp"

namespace forager::verify {


struct Report {
    std::string chart;
    int initial_leaf = -1;
    std::size_t configurations = 0; // distinct chart configurations reached
    std::size_t nodes = 0;          // (configuration, environment memory) pairs
    std::size_t pairs = 0;          // (node, valuation) pairs fed to the chart
    std::size_t transitions = 0;    // pairs on which a row fired
    double explore_ms = 0;
    double check_ms = 0;
    std::vector<CheckResult> checks;
    std::vector<RequirementResult> requirements; // verify/requirements.hpp, in its order
    bool holds() const; // every check, and every requirement that applies
};

// Explores `chart` from its initial configuration and runs every check.
Report check_chart(const Chart& chart);

} // namespace forager::verify
