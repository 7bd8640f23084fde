// `safe-stop`: the fallback forager-ev3 switches to when a run-time monitor
// fires (docs/assurance.md). Simplex's simple controller: it does one thing,
// the Battery Low behavior's last state (motors off for good), entered at
// once wherever the robot is. Why this one: a stopped robot cannot leave the
// area, push objects or drain the battery, and its safety rests on no
// assumption the monitors found broken (it reads no sensor). A "follow the
// line home, then stop" fallback would rest on fair-return and on the sensors
// that just misbehaved. `forager check --chart safe-stop` holds.
#include <boost/mpl/vector.hpp>

#include "statecharts/blocks.hpp"
#include "statecharts/charts.hpp"
#include "statecharts/msm_reflect.hpp"

namespace forager {
namespace {
using namespace forager::blocks;

// Battery Low's end, alone: stopped, and no row leaves it.
struct StopNow_ : Machine<StopNow_> {
    static constexpr const char* name = "BatteryLow";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::BatteryLow;
    using initial_state = Stopped;
    struct transition_table : boost::mpl::vector<> {};
};
using StopNow = Sub<StopNow_>;

struct SafeStop_ : Machine<SafeStop_> {
    static constexpr const char* name = "safe-stop";
    using initial_state = StopNow;
    struct transition_table : boost::mpl::vector<> {};
};
using SafeStop = Sub<SafeStop_>;

} // namespace

std::unique_ptr<Chart> make_safe_stop_chart() { return msm_reflect::make_instance<SafeStop>("safe-stop"); }

} // namespace forager
