#pragma once
// One check's verdict: its findings, each with a shortest counterexample.
#include <string>
#include <vector>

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

} // namespace forager::verify
