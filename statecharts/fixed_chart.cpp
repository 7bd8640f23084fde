// The `fixed` chart: the design forager recommends. Same building blocks as
// `paper`; every difference is listed with its reason in docs/fixed-chart.md.
#include "statecharts/charts.hpp"
#include "statecharts/fixed_table.hpp"

namespace forager {
namespace {
// Changes 21-23: the search and the exit from home back off a short way, and a
// straight run home that outlasts the area is blocked.
struct WayHome {
    static constexpr const char* name = "fixed";
    using ExitByBackoff = fixed_parts::ExitByBackoff;
    using Search = fixed_parts::Search;
    using Return = fixed_parts::Return;
    using Night = fixed_parts::Night;
    using BatteryLow = fixed_parts::BatteryLow;
};
} // namespace

std::unique_ptr<Chart> make_fixed_chart(ExitMode exit) { return fixed_parts::make_fixed_with<WayHome>(exit); }

} // namespace forager
