#pragma once
// Deliberately broken variants of the `fixed` chart (changes 1-26), for the mutation tests
// and the SPIN cross-check. Each is fixed with one edit, written as a diff (the
// row as shipped, then as broken) against the tables of fixed_parts.hpp
// themselves, or against the copy of the top-level table below. Each variant
// is a whole Boost.MSM machine, slow to compile: they are instantiated in a
// few files (mutation_top.cpp, mutation_home.cpp, mutation_search.cpp) only.
#include <boost/mpl/contains.hpp>
#include <boost/mpl/remove.hpp>
#include <boost/mpl/replace.hpp>
#include <boost/mpl/transform.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mutation_catalog.hpp"
#include "statecharts/fixed_parts.hpp"
#include "statecharts/msm_reflect.hpp"

namespace forager::mutation {
using namespace forager::fixed_parts;
namespace mpl = boost::mpl;
// fixed's parts since changes 24-26 (fixed_chart.cpp): they hide fixed-v2's of the same names.
using Search = v3::Search;
using Return = v3::Return;
using Night = v3::Night;
using BatteryLow = v3::BatteryLow;

// --- editing a transition table ---

// Table with the row Old replaced by New (Old must be in it).
template <class Table, class Old, class New>
struct replace_row {
    static_assert(mpl::contains<Table, Old>::value, "the row to replace is not in the table");
    using type = typename mpl::replace<Table, Old, New>::type;
};
template <class Table, class Old, class New> using Replace = typename replace_row<Table, Old, New>::type;

// Table without the row Old (which must be in it).
template <class Table, class Old>
struct remove_row {
    static_assert(mpl::contains<Table, Old>::value, "the row to remove is not in the table");
    using type = typename mpl::remove<Table, Old>::type;
};
template <class Table, class Old> using Remove = typename remove_row<Table, Old>::type;

// A row with the state Old, as its source or target, replaced by New: how an
// edited submachine takes the place of the shipped one in its parent's table.
template <class S, class Old, class New> struct subst { using type = S; };
template <class Old, class New> struct subst<Old, Old, New> { using type = New; };
template <class Row, class Old, class New> struct swap_in_row;
template <class S, class T, class G, class Old, class New>
struct swap_in_row<boost::msm::front::Row<S, msm_rows::Tick, T, msm_rows::Fired<G>, msm_rows::If<G>>, Old, New> {
    using type = Go<typename subst<S, Old, New>::type, typename subst<T, Old, New>::type, G>;
};
template <class Table, class Old, class New>
struct swap_state {
    using type = typename mpl::transform<Table, swap_in_row<mpl::_1, Old, New>>::type;
};
template <class Table, class Old, class New> using SwapState = typename swap_state<Table, Old, New>::type;

// What msm_reflect reads off a submachine besides its table (the behavior it
// belongs to, a way home), carried over to its edited copy.
template <class F, class = void> struct MissionOf {};
template <class F> struct MissionOf<F, std::void_t<decltype(F::mission)>> { static constexpr AdvancedBehavior advanced = F::mission; };
template <class F, class = void> struct HeadsHomeOf {};
template <class F> struct HeadsHomeOf<F, std::void_t<decltype(F::heads_home)>> { static constexpr bool heads_home = F::heads_home; };

// The submachine Front with the transition table Table (an edit of Front's own).
template <class Front, class Table>
struct Edited_ : Machine<Edited_<Front, Table>>, MissionOf<Front>, HeadsHomeOf<Front> {
    static constexpr const char* name = Front::name;
    using initial_state = typename Front::initial_state;
    using transition_table = Table;
};
template <class Front, class Table> using Edited = Sub<Edited_<Front, Table>>;

// --- the fixed chart's top level ---

// A copy of the table in statecharts/fixed_chart.cpp (which keeps it to
// itself); Mutation.ControlIsTheShippedChart shows the copy is faithful.
using ExitHome = ExitByBackoff; // the state as fixed's table names it
using FixedTop = mpl::vector<
    //  source     target      guard
    Go< Search,    Grasp,      all<obj, R<N::N3>, away_from_home, no<work_over>, no<batt_low>> >,
    Go< Search,    Night,      all<work_over, R<N::N3>, no<batt_low>> >,
    Go< Search,    BatteryLow, all<batt_low, R<N::N3>> >,
    Go< Grasp,     Return,     all<grip_done, obj, R<N::fixed::N5>, no<batt_low>> >,
    Go< Grasp,     Reopen,     all<grip_done, no<obj>, no<batt_low>> >,
    Go< Grasp,     BatteryLow, all<batt_low, R<N::N3>> >,
    Go< Return,    Release,    all<hive, no<batt_low>> >,
    Go< Return,    Reopen,     all<no<hive>, R<N::fixed::N6>> >,
    Go< Return,    BatteryLow, all<batt_low, R<N::N3>> >,
    Go< Reopen,    Search,     all<grip_done, no<batt_low>> >,
    Go< Reopen,    BatteryLow, all<batt_low, R<N::N3>> >,
    Go< Release,   ExitHome,   all<grip_done, R<N::fixed::N7>, no<batt_low>> >,
    Go< Release,   Night,      all<grip_done, work_over, R<N::N3>, no<batt_low>> >,
    Go< Release,   BatteryLow, all<batt_low, R<N::N3>> >,
    Go< ExitHome,  Search,     all<turn_done, R<N::fixed::N4>> >,
    Go< ExitHome,  Night,      all<turn_done, work_over, R<N::N3>, no<batt_low>> >,
    Go< ExitHome,  BatteryLow, all<batt_low, R<N::N3>> >,
    Go< Night,     ExitHome,   all<rest_over, no<batt_low>> >,
    Go< Night,     BatteryLow, all<batt_low, R<N::N3>> >
>;

// A whole chart with the top-level table Table, starting in Initial.
template <class Table, class Initial = Search>
struct Top_ : Machine<Top_<Table, Initial>> {
    using initial_state = Initial;
    using transition_table = Table;
};
template <class Table, class Initial = Search> using Top = Sub<Top_<Table, Initial>>;
// fixed with its submachine Old replaced by New, in every row and as the initial state.
template <class Old, class New> using TopWith = Top<SwapState<FixedTop, Old, New>, typename subst<Search, Old, New>::type>;

// --- the variants (mutation_top.cpp) ---

// As shipped: every check holds.
using Control = Top<FixedTop>;
// A guard term dropped: Search -> Grasp loses !batt_low, so it and
// Search -> BatteryLow are enabled together (conflict).
using DroppedTerm = Top<Replace<FixedTop,
    Go< Search,    Grasp,      all<obj, R<N::N3>, away_from_home, no<work_over>, no<batt_low>> >,
    Go< Search,    Grasp,      all<obj, R<N::N3>, away_from_home, no<work_over>> >>>;
// Two guards made to overlap: Release -> ExitHome loses N7fix (work time not
// over), so it and Release -> Night are enabled together (conflict).
using Overlap = Top<Replace<FixedTop,
    Go< Release,   ExitHome,   all<grip_done, R<N::fixed::N7>, no<batt_low>> >,
    Go< Release,   ExitHome,   all<grip_done, no<batt_low>> >>>;
// A target swapped: at the hive the robot searches on instead of releasing,
// wandering with the object it holds; Release is never entered.
using SwappedTarget = Top<Replace<FixedTop,
    Go< Return,    Release,    all<hive, no<batt_low>> >,
    Go< Return,    Search,     all<hive, no<batt_low>> >>>;

// --- (mutation_home.cpp) ---

// A row removed: nothing leaves Night after the rest (deadlock in Rest).
using RemovedExit = Top<Remove<FixedTop,
    Go< Night,     ExitHome,   all<rest_over, no<batt_low>> >>>;
// A row removed: battery low on the way home with an object does not switch
// to BatteryLow, so the robot never stops (Return's own rows all want the
// battery fine to leave). It still heads home: no invariant breaks.
using ReturnKeepsGoing = Top<Remove<FixedTop,
    Go< Return,    BatteryLow, all<batt_low, R<N::N3>> >>>;
// A negotiator swapped: Return -> Reopen gives up on N4fix (work time not
// over, battery fine), which is N6fix without its !obj: away from the hive the
// gripper opens on the object it holds (Reopen runs the Release phase).
using ReopenHolding = Top<Replace<FixedTop,
    Go< Return,    Reopen,     all<no<hive>, R<N::fixed::N6>> >,
    Go< Return,    Reopen,     all<no<hive>, R<N::fixed::N4>> >>>;
// A negotiator swapped in a submachine: Night rests on the paper's literal N8
// (the hive *not* detected) instead of N8fix, so it rests away from home.
using NightRestsAway = TopWith<Night, Sub<Night_<Return, all<R<N::paper::N8>, no<batt_low>>>>>;

// --- (mutation_search.cpp) ---

// Search with its AvoidEdges and AvoidObstacle submachines replaced.
using SearchFront = ZonedSearch_<AvoidEdges, AvoidObstacle>;
using EdgesFront = AvoidEdges_<Reverse, reverse_done, no<batt_low>>;
using ObstacleFront = AvoidObstacle_<Reverse, reverse_done, no<batt_low>>;
template <class Edges, class Obstacle>
using SearchWith = TopWith<Search,
    Edited<SearchFront, SwapState<SwapState<SearchFront::transition_table, AvoidEdges, Edges>, AvoidObstacle, Obstacle>>>;
template <class Old, class New>
using EditedAvoidEdges = Edited<EdgesFront, Replace<EdgesFront::transition_table, Old, New>>;
template <class Old, class New>
using EditedAvoidObstacle = Edited<ObstacleFront, Replace<ObstacleFront::transition_table, Old, New>>;

// A target swapped in AvoidEdges: a backoff that ends on the line backs off
// again instead of turning (TurnOnLine): an edge restarts the backoff, and
// TurnOnLine is never entered (unreachable).
using LineRestartsBackoff = SearchWith<
    EditedAvoidEdges<
        Go< Reverse,    TurnOnLine, all<reverse_done, edge, no<batt_low>> >,
        Go< Reverse,    Reverse,    all<reverse_done, edge, no<batt_low>> >>,
    AvoidObstacle>;
// A guard term dropped in AvoidObstacle: Turn -> Backoff loses !edge, so with
// an edge and a touch held the two rows ping-pong (livelock), as the comment
// on that row in fixed_parts.hpp warns.
using AvoidPingPong = SearchWith<
    AvoidEdges,
    EditedAvoidObstacle<
        Go< Turn,       Reverse,    all<obstacle, no<edge>, no<batt_low>> >,
        Go< Turn,       Reverse,    all<obstacle, no<batt_low>> >>>;
// A guard term dropped in Search: Wander -> AvoidEdges loses !batt_low, so on
// an edge with the battery low the robot backs off from the edge first instead
// of heading home (one step late: the next tick goes home).
using EdgeBeforeBattery = TopWith<Search,
    Edited<SearchFront, Replace<SearchFront::transition_table,
        Go< Wander,     AvoidEdges, all<R<N::N2>, edge, no<batt_low>> >,
        Go< Wander,     AvoidEdges, all<R<N::N2>, edge> >>>>;

// --- the way home by dead reckoning (changes 24-25, mutation_home.cpp) ---

using ReturnFront = HomingReturn_<ReturnAvoid>;
template <class Old, class New>
using ReturnWith = TopWith<Return, Edited<ReturnFront, Replace<ReturnFront::transition_table, Old, New>>>;
// A guard term dropped: the homing that outlasts straight_max_s falls back
// even when pressed, so it and the avoid are enabled together (conflict).
using LostWhilePressed = ReturnWith<
    Go< Homing,     Straight,   lost_way >,
    Go< Homing,     Straight,   all<run_over, no<edge>, no<far_edge>> >>;
// A target swapped: the turn onto the line goes back to homing instead of
// following it; FarFollow is never entered (unreachable). Before change 29
// homing and aligning could also take turns for good without a fair chance at
// the hive (live.grasp-released); now homing answers the hive first.
using AlignBackToHoming = ReturnWith<
    Go< Align,      FarFollow,  turn_done >,
    Go< Align,      Homing,     turn_done >>;

// The variant compiled behind the Chart interface, its graph named `name`.
template <class Variant>
Mutant mutant(const char* name, std::vector<std::string> breaks) {
    return {name, std::move(breaks), [name] { return msm_reflect::make_instance<Variant>(name); }};
}

} // namespace forager::mutation
