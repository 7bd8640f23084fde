#pragma once
// forager's checks of a compiled chart. Each has a name, a verdict and, when
// violated, findings with a shortest counterexample (breadth-first).
#include <string>
#include <vector>

#include "verify/explore.hpp"
#include "verify/trace.hpp"

namespace forager::verify {

struct Finding {
    std::string summary;
    Trace trace; // empty for findings that are not about a run (an unreachable row)
};

struct CheckResult {
    std::string name;  // "livelock"
    std::string title; // one line: what it checks
    std::vector<Finding> findings;
    bool holds() const { return findings.empty(); }
};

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
    bool holds() const;
};

// Explores `chart` from its initial configuration and runs every check.
Report check_chart(const Chart& chart);

} // namespace forager::verify
