#pragma once
// A check report as text (for people) and JSON (for tools).
#include <nlohmann/json.hpp>
#include <string>

#include "verify/checks.hpp"

namespace forager::verify {

// Every check with its verdict; the first `traces` findings of each violated
// check with their counterexample.
std::string format_report(const Report& r, const ChartGraph& g, int traces = 2);
nlohmann::json report_json(const Report& r, const ChartGraph& g);

} // namespace forager::verify
