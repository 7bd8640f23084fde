#pragma once
// The charts forager ships, by name: what `--chart NAME` picks. Each chart is
// in its own translation unit because Boost.MSM tables are expensive to compile.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/chart.hpp"
#include "core/params.hpp"

namespace forager {

const std::vector<std::string>& chart_names();
// Throws std::invalid_argument naming the chart and the known ones.
// `exit`: the ExitHome submachine (the paper's two strategies, Params::exit_home).
std::unique_ptr<Chart> make_chart(std::string_view name, ExitMode exit = ExitMode::BackoffTurn);

std::unique_ptr<Chart> make_paper_chart(ExitMode exit);
std::unique_ptr<Chart> make_fixed_chart(ExitMode exit);
// fixed before changes 21-23 (docs/fixed-chart.md), for comparison.
std::unique_ptr<Chart> make_fixed_v1_chart(ExitMode exit);
// fixed before changes 24-26: the robot with one floor sensor and no odometry.
std::unique_ptr<Chart> make_fixed_v2_chart(ExitMode exit);
// The run-time fallback (docs/assurance.md): stopped at once, for good. It has
// no way out of home, so it is the same chart for either ExitMode.
std::unique_ptr<Chart> make_safe_stop_chart();

} // namespace forager
