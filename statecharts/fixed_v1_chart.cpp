// `fixed-v1`: the `fixed` chart before changes 21-23 (docs/fixed-chart.md), kept
// so that sweeps can compare the recommended design with the one it replaced.
#include "statecharts/charts.hpp"
#include "statecharts/fixed_table.hpp"

namespace forager {

std::unique_ptr<Chart> make_fixed_v1_chart(ExitMode exit) { return fixed_parts::make_fixed_with<fixed_parts::v1::Parts>(exit); }

} // namespace forager
