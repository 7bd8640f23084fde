// The `fixed` chart: the design forager recommends. Same building blocks as
// `paper`; every difference is listed with its reason in docs/fixed-chart.md.
#include "statecharts/blocks.hpp"
#include "statecharts/charts.hpp"
#include "statecharts/msm_reflect.hpp"
#include "statecharts/negotiators.hpp"

namespace forager {
namespace {
using namespace forager::blocks;
namespace N = forager::negotiators;
template <class Neg> using R = Ref<Neg>;

// Delivered objects press the bumper at home: there a touch is not the obstacle.
using obstacle = all<touch, no<hive>>;

// `Extra...`: conjuncts added while searching (battery low leaves at once).
template <class... Extra>
struct Avoid_ : Machine<Avoid_<Extra...>> {
    static constexpr const char* name = "Avoid";
    using initial_state = Backoff;
    struct transition_table : boost::mpl::vector<
        //  source    target   guard
        // an edge behind the robot ends the backoff instead of restarting it
        Go< Backoff,  Turn,    all<any<backoff_done, edge>, Extra...> >,
        // ... and an obstacle met while turning on the edge does not send it back
        // over the line: the turn goes on (without this the two rows ping-pong)
        Go< Turn,     Backoff, all<obstacle, no<edge>, Extra...> >
    > {};
};
using Avoid = Sub<Avoid_<no<batt_low>>>; // while searching
using ReturnAvoid = Sub<Avoid_<>>;       // on the way home
using ExitHome = Sub<ExitHome_<no<batt_low>>>;

struct Search_ : Machine<Search_> {
    static constexpr const char* name = "Search";
    static constexpr Mission mission = Mission::Search;
    using initial_state = Wander;
    struct transition_table : boost::mpl::vector<
        //  source   target   guard
        Go< Wander,  Avoid,   all<R<N::N2>, any<edge, obstacle>, no<batt_low>> >,
        Go< Avoid,   Wander,  all<turn_done, no<batt_low>> >
    > {};
};
using Search = Sub<Search_>;

struct Return_ : Machine<Return_> {
    static constexpr const char* name = "Return";
    static constexpr Mission mission = Mission::CollectObject; // when carrying
    static constexpr bool heads_home = true;
    using initial_state = Straight;
    struct transition_table : boost::mpl::vector<
        //  source      target      guard
        Go< Straight,   EdgeFollow, all<edge, no<obstacle>> >,
        Go< Straight,   ReturnAvoid, all<obstacle, R<N::N7>> >,
        Go< EdgeFollow, ReturnAvoid, all<obstacle, R<N::N7>> >,
        Go< ReturnAvoid, Straight,  turn_done >
    > {};
};
using Return = Sub<Return_>;

struct Night_ : Machine<Night_> {
    static constexpr const char* name = "Night";
    static constexpr Mission mission = Mission::ReturnToHive;
    using initial_state = Return;
    struct transition_table : boost::mpl::vector<
        //  source   target  guard
        Go< Return,  Rest,   all<R<N::fixed::N8>, no<batt_low>> >
    > {};
};
using Night = Sub<Night_>;

struct BatteryLow_ : Machine<BatteryLow_> {
    static constexpr const char* name = "BatteryLow";
    static constexpr Mission mission = Mission::BatteryLow;
    using initial_state = Return;
    struct transition_table : boost::mpl::vector<
        //  source   target    guard
        Go< Return,  Stopped,  hive >
    > {};
};
using BatteryLow = Sub<BatteryLow_>;

// Guards of rows leaving one state are disjoint, and battery low wins everywhere.
struct Fixed_ : Machine<Fixed_> {
    static constexpr const char* name = "fixed";
    using initial_state = Search;
    struct transition_table : boost::mpl::vector<
        //  source     target      guard
        Go< Search,    Grasp,      all<obj, R<N::N3>, no<hive>, no<work_over>, no<batt_low>> >,
        Go< Search,    Night,      all<work_over, R<N::N3>, no<batt_low>> >,
        Go< Search,    BatteryLow, all<batt_low, R<N::N3>> >,
        Go< Grasp,     Return,     all<grip_done, obj, R<N::fixed::N5>, no<batt_low>> >,
        // closed on nothing: open the gripper again, back away, search on
        Go< Grasp,     Release,    all<grip_done, no<obj>, no<batt_low>> >,
        Go< Grasp,     BatteryLow, all<batt_low, R<N::N3>> >,
        Go< Return,    Release,    all<hive, no<batt_low>> >,
        // object lost on the way: open the (empty) gripper before searching on
        Go< Return,    Release,    all<no<hive>, R<N::fixed::N6>> >,
        Go< Return,    BatteryLow, all<batt_low, R<N::N3>> >,
        Go< Release,   ExitHome,   all<grip_done, R<N::fixed::N7>, no<batt_low>> >,
        Go< Release,   Night,      all<grip_done, work_over, R<N::N3>, no<batt_low>> >,
        Go< Release,   BatteryLow, all<batt_low, R<N::N3>> >,
        Go< ExitHome,  Search,     all<turn_done, R<N::fixed::N4>> >,
        Go< ExitHome,  Night,      all<turn_done, work_over, R<N::N3>, no<batt_low>> >,
        Go< ExitHome,  BatteryLow, all<batt_low, R<N::N3>> >,
        Go< Night,     ExitHome,   all<rest_over, no<batt_low>> >,
        Go< Night,     BatteryLow, all<batt_low, R<N::N3>> >
    > {};
};
using Fixed = Sub<Fixed_>;

} // namespace

std::unique_ptr<Chart> make_fixed_chart() {
    static const ChartGraph graph = msm_reflect::read_graph<Fixed>("fixed");
    return std::make_unique<msm_reflect::MsmChart<Fixed>>(graph);
}

} // namespace forager
