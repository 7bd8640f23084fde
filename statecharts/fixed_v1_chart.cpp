// `fixed-v1`: the `fixed` chart before changes 21-22 (docs/fixed-chart.md), kept so
// that sweeps can compare the recommended design with the one it replaced.
#include "statecharts/charts.hpp"
#include "statecharts/fixed_table.hpp"
#include "statecharts/msm_reflect.hpp"

namespace forager {
namespace {
using namespace forager::fixed_parts;

// Changes 1-20: searching, the 3 s backoff; only a press turns the straight run back.
struct WayHomeV1 {
    static constexpr const char* name = "fixed-v1";
    using Search = v1::Search;
    using Return = v1::Return;
    using Night = v1::Night;
    using BatteryLow = v1::BatteryLow;
};

} // namespace

std::unique_ptr<Chart> make_fixed_v1_chart(ExitMode exit) {
    if (exit == ExitMode::EdgeFollow)
        return msm_reflect::make_instance<Fixed<Sub<ExitAlongLine_<no<batt_low>>>, WayHomeV1>>("fixed-v1");
    return msm_reflect::make_instance<Fixed<ExitByBackoff, WayHomeV1>>("fixed-v1");
}

} // namespace forager
