#pragma once
// A mission's report: per-object collection times beside the paper's Table 2,
// counts, failures, and how much faster than real time it ran.
#include <nlohmann/json.hpp>
#include <string>

#include "sim/mission.hpp"

namespace forager::sim {

// Table 2 of the paper: seconds to collect each of the nine objects (average 225 s).
inline constexpr double kPaperTable2[9] = {198, 182, 244, 208, 245, 291, 247, 157, 250};
inline constexpr double kPaperAverage = 225;

std::string format_report(const MissionResult& r);
nlohmann::json report_json(const MissionResult& r);

} // namespace forager::sim
