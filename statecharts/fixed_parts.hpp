#pragma once
// The submachines of the `fixed` chart, shared by its top-level table
// (fixed_chart.cpp) and by the tests that build broken variants of it.
#include "statecharts/blocks.hpp"
#include "statecharts/negotiators.hpp"

namespace forager::fixed_parts {
using namespace forager::blocks;
namespace N = forager::negotiators;
template <class Neg> using R = Ref<Neg>;

// Delivered objects press the bumper at home: there a touch is not the obstacle.
using obstacle = all<touch, no<hive>>;

// A backoff that ends with the line still under the sensor ran along the line
// (or back over it): the turn from there is away from that same line, and
// backing off again at once would only run on along it (change 20).
struct TurnOnLine : Leaf<Phase::Turn> { static constexpr const char* name = "TurnOnLine"; };

// Avoid Edges and Avoid Obstacle are two submachines (the paper names two
// behaviors): backing away from the line, the line itself must not end the
// backoff; backing away from an obstacle, a line behind the robot must.
// `Back`, `Backed`: the backing leaf and its timer (Backoff and backoff_done,
// or while searching Reverse and reverse_done, change 22).
// `Extra...`: conjuncts added while searching (battery low leaves at once).
template <class Back, class Backed, class... Extra>
struct AvoidEdges_ : Machine<AvoidEdges_<Back, Backed, Extra...>> {
    static constexpr const char* name = "AvoidEdges";
    using initial_state = Back;
    struct transition_table : boost::mpl::vector<
        //  source      target      guard
        Go< Back,       Turn,       all<Backed, no<edge>, Extra...> >,
        Go< Back,       TurnOnLine, all<Backed, edge, Extra...> >,
        // a turn that brings the line under the (front) sensor backs off from it
        // again instead of turning the sensor out past the line
        Go< Turn,       Back,       all<any<edge, obstacle>, Extra...> >,
        Go< TurnOnLine, Back,       all<obstacle, no<edge>, Extra...> >
    > {};
};

template <class Back, class Backed, class... Extra>
struct AvoidObstacle_ : Machine<AvoidObstacle_<Back, Backed, Extra...>> {
    static constexpr const char* name = "AvoidObstacle";
    using initial_state = Back;
    struct transition_table : boost::mpl::vector<
        //  source    target   guard
        // an edge behind the robot ends the backoff instead of restarting it
        Go< Back,     Turn,    all<any<Backed, edge>, Extra...> >,
        // ... and an obstacle met while turning on the edge does not send it back
        // over the line: the turn goes on (without this the two rows ping-pong)
        Go< Turn,     Back,    all<obstacle, no<edge>, Extra...> >
    > {};
};
// While searching, a short backoff (change 22): half of a search went into 3 s
// backoffs, and a short one rarely reaches the line behind the robot.
using AvoidEdges = Sub<AvoidEdges_<Reverse, reverse_done, no<batt_low>>>;       // while searching
using AvoidObstacle = Sub<AvoidObstacle_<Reverse, reverse_done, no<batt_low>>>; // while searching
using ReturnAvoid = Sub<AvoidObstacle_<Backoff, backoff_done>>;                 // on the way home
// Out of home a short backoff too (change 23): released on the line (the hive
// seen while aligning), a blind 3 s backoff crosses it.
using ExitByBackoff = Sub<ExitByBackoff_<Reverse, reverse_done, no<batt_low>>>; // fixed's default exit (ExitMode::BackoffTurn)

template <class AvoidEdges, class AvoidObstacle>
struct Search_ : Machine<Search_<AvoidEdges, AvoidObstacle>> {
    static constexpr const char* name = "Search";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::Search;
    using initial_state = Wander;
    struct transition_table : boost::mpl::vector<
        //  source   target   guard
        Go< Wander,         AvoidEdges,    all<R<N::N2>, edge, no<batt_low>> >,
        // any touch starts one backoff and turn, at home too (the hive itself presses
        // the bumper); only the restarts inside the avoid ignore a touch at home
        Go< Wander,         AvoidObstacle, all<R<N::N2>, touch, no<edge>, no<batt_low>> >,
        Go< AvoidEdges,     Wander,        all<turn_done, no<batt_low>> >,
        Go< AvoidObstacle,  Wander,        all<turn_done, no<batt_low>> >
    > {};
};
using Search = Sub<Search_<AvoidEdges, AvoidObstacle>>;

// Scan for Hive, with the line met at any angle: the straight run ends facing
// the line, and a left turn in place (Align, turn_s) puts the line on the
// robot's right, the side edge following keeps it on. Straight into edge
// following, a steep approach crosses the 2 cm line, or meets it from the
// wrong side, and follows it from outside the area (docs/fixed-chart.md).
// `StraightBlocked`: what turns the straight run back (fixed-v1: a press, as `Bumped`).
template <class Avoid, class LineSeen, class Bumped, class StraightBlocked = Bumped>
struct AlignedReturn_ : Machine<AlignedReturn_<Avoid, LineSeen, Bumped, StraightBlocked>> {
    static constexpr const char* name = "Return";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::CollectObject; // when carrying
    static constexpr bool heads_home = true;
    using initial_state = Straight;
    struct transition_table : boost::mpl::vector<
        //  source      target      guard
        Go< Straight,   Align,      LineSeen >,
        Go< Straight,   Avoid,      StraightBlocked >,
        Go< Align,      EdgeFollow, turn_done >,
        Go< EdgeFollow, Avoid,      Bumped >,
        Go< Avoid,      Straight,   turn_done >
    > {};
};
// On the way home a touch near the hive is the pile of delivered objects: they
// lie where the robot stopped for the hive, so the next return presses them
// just before it reads 50 cm. Push on to the hive; turned back, a return can
// meet the pile again and again (docs/fixed-chart.md change 18).
using in_the_way = all<touch, no<near_hive>>;
using line_seen = all<edge, no<in_the_way>>;
using bumped = all<in_the_way, R<N::N7>>;
// A straight run that outlasts the area is blocked: the held object pushed
// into the obstacle, where the bumpers beside the jaws never touch it (change 21).
using blocked = any<bumped, all<run_over, no<edge>>>;
using Return = Sub<AlignedReturn_<ReturnAvoid, line_seen, bumped, blocked>>;

// The gripper opened away from the hive (closed on nothing, or the object was
// lost on the way home): search on from where it stands. The backoff and turn
// out of home, run here, backed blindly over the line (change 19).
struct Reopen : Leaf<Phase::Release> {
    static constexpr const char* name = "Reopen";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::CollectObject;
};

template <class Way> using NightOf = Sub<Night_<Way, all<R<N::fixed::N8>, no<batt_low>>>>;
using Night = NightOf<Return>;
using BatteryLow = Sub<BatteryLow_<Return>>;

// Grasp only away from home (change 5): where the hive echoes.
using away_from_hive = no<hive>;

// Changes 24-26 (issue 23): the far floor sensor and path integration.
// Change 26: searching in the home zone (where dead reckoning puts the hive
// within at_home_cm), the robot heads out of it, and grasps nothing there
// (AwayFromHome): the objects there are delivered ones. Change 29: heading out
// answers the line and the obstacle as wandering does, on the tick, and gives
// way to the way home when work time is over.
template <class AvoidEdges, class AvoidObstacle>
struct ZonedSearch_ : Machine<ZonedSearch_<AvoidEdges, AvoidObstacle>> {
    static constexpr const char* name = "Search";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::Search;
    using initial_state = Wander;
    struct transition_table : boost::mpl::vector<
        //  source          target         guard
        Go< Wander,         AvoidEdges,    all<R<N::N2>, edge, no<batt_low>> >,
        Go< Wander,         AvoidObstacle, all<R<N::N2>, touch, no<edge>, no<batt_low>> >,
        Go< Wander,         Outward,       all<at_home, no<edge>, no<touch>, no<work_over>, no<batt_low>> >,
        Go< Outward,        Wander,        all<no<at_home>, no<edge>, no<touch>, no<work_over>, no<batt_low>> >,
        Go< Outward,        AvoidEdges,    all<edge, no<batt_low>> >,
        Go< Outward,        AvoidObstacle, all<touch, no<edge>, no<batt_low>> >,
        Go< AvoidEdges,     Wander,        all<turn_done, no<batt_low>> >,
        Go< AvoidObstacle,  Wander,        all<turn_done, no<batt_low>> >
    > {};
};
using away_from_home = all<no<hive>, no<at_home>>;

// Change 24: the way home steers for the hive by dead reckoning (Homing). The
// line met on the way (on either floor sensor: the estimate is off) is
// followed home as before; so is a return that does not reach the hive within
// straight_max_s, after a straight run to the line. Change 25: the line is
// seen and followed on the far floor sensor, ahead of the held object and of
// what it pushes, which stay inside (FarFollow). Change 27: the near sensor
// on the line while the far one follows it means the body is crossing it:
// turn away again (Align), as on first meeting it; at the hive the release
// goes first.
// Change 29: at the hive every row of the way home gives way, so that the
// release (the rest, the stop) comes on the tick the hive is seen.
using crossing = all<line_seen, no<hive>>;
using far_line_seen = all<any<edge, far_edge>, no<in_the_way>, no<hive>>;
using lost_way = all<run_over, no<edge>, no<far_edge>, no<in_the_way>, no<hive>>;
using far_blocked = any<bumped, all<run_over, no<edge>, no<far_edge>, no<hive>>>;
template <class Avoid>
struct HomingReturn_ : Machine<HomingReturn_<Avoid>> {
    static constexpr const char* name = "Return";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::CollectObject; // when carrying
    static constexpr bool heads_home = true;
    using initial_state = Homing;
    struct transition_table : boost::mpl::vector<
        //  source      target      guard
        Go< Homing,     Align,      far_line_seen >,
        Go< Homing,     Avoid,      bumped >,
        Go< Homing,     Straight,   lost_way >,
        Go< Straight,   Align,      far_line_seen >,
        Go< Straight,   Avoid,      far_blocked >,
        Go< Align,      FarFollow,  turn_done >,
        Go< FarFollow,  Avoid,      bumped >,
        Go< FarFollow,  Align,      crossing >,
        Go< Avoid,      Straight,   turn_done >
    > {};
};

namespace v3 {
using Search = Sub<ZonedSearch_<AvoidEdges, AvoidObstacle>>;
// Change 28: on the way home a short backoff too; the 3 s blind one backed
// the robot over the line behind it.
using Return = Sub<HomingReturn_<Sub<AvoidObstacle_<Reverse, reverse_done>>>>;
using Night = NightOf<Return>;
using BatteryLow = Sub<BatteryLow_<Return>>;
} // namespace v3

// fixed-v1 (the chart before changes 21-23, kept for comparison): searching and
// leaving home, it backs off backoff_s; only a press turns the straight run
// home back.
namespace v1 {
using Search = Sub<Search_<Sub<AvoidEdges_<Backoff, backoff_done, no<batt_low>>>, Sub<AvoidObstacle_<Backoff, backoff_done, no<batt_low>>>>>;
using Return = Sub<AlignedReturn_<ReturnAvoid, line_seen, bumped>>;
using Night = NightOf<Return>;
using BatteryLow = Sub<BatteryLow_<Return>>;
// Changes 1-20, as fixed_table.hpp takes them.
using ExitByBackoff = Sub<ExitByBackoff_<Backoff, backoff_done, no<batt_low>>>;
struct Parts {
    static constexpr const char* name = "fixed-v1";
    using AwayFromHome = away_from_hive;
    using ExitByBackoff = v1::ExitByBackoff;
    using Search = v1::Search;
    using Return = v1::Return;
    using Night = v1::Night;
    using BatteryLow = v1::BatteryLow;
};
} // namespace v1

} // namespace forager::fixed_parts
