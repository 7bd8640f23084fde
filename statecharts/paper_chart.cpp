// The `paper` chart: the eight negotiators exactly as section 3 writes them.
// Where the text is ambiguous or contradicts itself, the literal reading is
// kept (docs/paper-readings.md); the checker shows what each one causes.
#include "statecharts/blocks.hpp"
#include "statecharts/charts.hpp"
#include "statecharts/msm_reflect.hpp"
#include "statecharts/negotiators.hpp"

namespace forager {
namespace {
using namespace forager::blocks;
namespace N = forager::negotiators;
template <class Neg> using R = Ref<Neg>;

// Avoid Edges / Avoid Obstacle: back off 3 s, then turn left or right for 1 s.
struct Avoid_ : Machine<Avoid_> {
    static constexpr const char* name = "Avoid";
    using initial_state = Backoff;
    struct transition_table : boost::mpl::vector<
        //  source    target  guard
        Go< Backoff,  Turn,   backoff_done >
    > {};
};
using Avoid = Sub<Avoid_>;

// Search = Wandering + Avoid Edges + Avoid Obstacle (section 2).
struct Search_ : Machine<Search_> {
    static constexpr const char* name = "Search";
    static constexpr AdvancedBehavior advanced = AdvancedBehavior::Search;
    using initial_state = Wander;
    struct transition_table : boost::mpl::vector<
        //  source   target   guard
        Go< Wander,  Avoid,   all<R<N::N2>, any<edge, touch>> >,
        // "suppressing": a new edge or touch restarts the avoid, even mid-backoff
        Go< Avoid,   Avoid,   all<R<N::N2>, any<edge, touch>> >,
        Go< Avoid,   Wander,  all<turn_done, R<N::N1>> >
    > {};
};
using Search = Sub<Search_>;

// Return to Hive includes Avoid Obstacle on the way (section 2).
using Return = Sub<Return_<Avoid, edge, all<touch, R<N::N7>>>>;

using Night = Sub<Night_<Return, R<N::paper::N8>>>;
using BatteryLow = Sub<BatteryLow_<Return>>;

// `Exit`: how the robot leaves home, ExitByBackoff_ or ExitAlongLine_ (blocks.hpp).
template <class Exit>
struct Paper_ : Machine<Paper_<Exit>> {
    using ExitHome = Exit;
    // The diagram's one "battery low, from anywhere" arrow, one row per state (N3).
    template <class From> using LowBattery = Go<From, BatteryLow, all<batt_low, R<N::N3>>>;
    static constexpr const char* name = "paper";
    using initial_state = Search;
    struct transition_table : boost::mpl::vector<
        //  source     target      guard
        Go< Search,    Grasp,      all<obj, R<N::N3>> >,
        Go< Search,    Night,      all<work_over, R<N::N3>> >,
        LowBattery<Search>,
        Go< Grasp,     Return,     all<grip_done, R<N::paper::N5>> >,
        LowBattery<Grasp>,
        Go< Return,    Release,    hive >,
        Go< Return,    Search,     all<no<obj>, R<N::paper::N6>> >,
        LowBattery<Return>,
        Go< Release,   ExitHome,   all<grip_done, R<N::N7>> >,
        Go< Release,   Night,      all<grip_done, work_over, R<N::N3>> >,
        LowBattery<Release>,
        // "or when touch sensor detects a collision ... Backoff and Turn"
        Go< ExitHome,  ExitHome,   all<touch, R<N::N7>> >,
        Go< ExitHome,  Search,     all<turn_done, R<N::paper::N4>> >,
        LowBattery<ExitHome>,
        // after the rest, wander again (N4); the exit strategy is the paper's for deliveries only
        Go< Night,     Search,     all<rest_over, R<N::paper::N4>> >,
        LowBattery<Night>
    > {};
};
template <class Exit> using Paper = Sub<Paper_<Exit>>;

} // namespace

std::unique_ptr<Chart> make_paper_chart(ExitMode exit) {
    if (exit == ExitMode::EdgeFollow) return msm_reflect::make_instance<Paper<Sub<ExitAlongLine_<>>>>("paper");
    return msm_reflect::make_instance<Paper<Sub<ExitByBackoff_<Backoff, backoff_done>>>>("paper");
}

} // namespace forager
