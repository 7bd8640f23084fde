// The `fixed` chart: the design forager recommends. Same building blocks as
// `paper`; every difference is listed with its reason in docs/fixed-chart.md.
#include "statecharts/charts.hpp"
#include "statecharts/fixed_parts.hpp"
#include "statecharts/msm_reflect.hpp"

namespace forager {
namespace {
using namespace forager::fixed_parts;

// Guards of rows leaving one state are disjoint, and battery low wins everywhere.
// `Exit`: how the robot leaves home, ExitByBackoff_ or ExitAlongLine_ (blocks.hpp).
template <class Exit>
struct Fixed_ : Machine<Fixed_<Exit>> {
    using ExitHome = Exit;
    // The diagram's one "battery low, from anywhere" arrow, one row per state (N3).
    template <class From> using LowBattery = Go<From, BatteryLow, all<batt_low, R<N::N3>>>;
    static constexpr const char* name = "fixed";
    using initial_state = Search;
    struct transition_table : boost::mpl::vector<
        //  source     target      guard
        Go< Search,    Grasp,      all<obj, R<N::N3>, no<hive>, no<work_over>, no<batt_low>> >,
        Go< Search,    Night,      all<work_over, R<N::N3>, no<batt_low>> >,
        LowBattery<Search>,
        Go< Grasp,     Return,     all<grip_done, obj, R<N::fixed::N5>, no<batt_low>> >,
        // closed on nothing: open the gripper again and search on from here
        Go< Grasp,     Reopen,     all<grip_done, no<obj>, no<batt_low>> >,
        LowBattery<Grasp>,
        Go< Return,    Release,    all<hive, no<batt_low>> >,
        // object lost on the way: open the (empty) gripper before searching on
        Go< Return,    Reopen,     all<no<hive>, R<N::fixed::N6>> >,
        LowBattery<Return>,
        Go< Reopen,    Search,     all<grip_done, no<batt_low>> >,
        LowBattery<Reopen>,
        Go< Release,   ExitHome,   all<grip_done, R<N::fixed::N7>, no<batt_low>> >,
        Go< Release,   Night,      all<grip_done, work_over, R<N::N3>, no<batt_low>> >,
        LowBattery<Release>,
        Go< ExitHome,  Search,     all<turn_done, R<N::fixed::N4>> >,
        Go< ExitHome,  Night,      all<turn_done, work_over, R<N::N3>, no<batt_low>> >,
        LowBattery<ExitHome>,
        Go< Night,     ExitHome,   all<rest_over, no<batt_low>> >,
        LowBattery<Night>
    > {};
};
template <class Exit> using Fixed = Sub<Fixed_<Exit>>;

} // namespace

std::unique_ptr<Chart> make_fixed_chart(ExitMode exit) {
    if (exit == ExitMode::EdgeFollow) return msm_reflect::make_instance<Fixed<Sub<ExitAlongLine_<no<batt_low>>>>>("fixed");
    return msm_reflect::make_instance<Fixed<ExitByBackoff>>("fixed");
}

} // namespace forager
