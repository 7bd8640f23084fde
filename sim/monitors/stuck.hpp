#pragma once
// stuck: the robot makes no progress, in one of three shapes, reported once:
// - confined in place: no delivery for MissionOptions::stuck_window_s while
//   not resting, and all that time within stuck_radius of one place;
// - confined at home: the same, but never out of the home area (the paper's
//   "stuck and unable to leave the home area");
// - a loop: on its way home with one object the robot is turned back (starts
//   a backoff) within turn_back_radius of where that return was turned back
//   before, after being farther than stuck_radius from there: it went round a
//   loop that does not reach the hive (the home pile's Avoid Obstacle, section 4).
// The window and radius scale with the arena (arena_scale()); turn_back_radius
// does not: how close two turn-backs of one loop fall is the robot's backoff
// and turn, the same in any arena.
// Its margin, `no-stuck`, the smaller of: 1 - (how long a confined shape has
// held)/window, at each position sample; and (distance from the nearest earlier
// turn-back place the robot had left - turn_back_radius)/turn_back_radius, at
// each turn-back on the way home (at most 1).
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "sim/parts/deliveries.hpp"
#include "sim/parts/part.hpp"

namespace forager::sim {

// The two confined shapes, over (time, position) samples of the stuck window:
// all within `radius` of the first, or all in the home area.
enum class Confinement : std::uint8_t { None, InPlace, AtHome };
Confinement confinement(const std::deque<std::pair<double, Vec>>& recent, const Arena& arena, double radius);

// The longest confined tail of the samples (at least the last one: a single
// sample is always in place); AtHome when that shape's tail is as long.
struct Confined {
    double since = 0;                      // the time of the tail's first sample
    Confinement shape = Confinement::None; // InPlace or AtHome (None: no samples)
};
Confined confined_tail(const std::deque<std::pair<double, Vec>>& recent, const Arena& arena, double radius);

// How much bigger than the default 180 x 120 cm arena this one is: the ratio of
// half-perimeters, (width + height) / (18 + 12) dm. The stuck window and radius
// are multiplied by it, so that "stuck" means the same in a small and a big arena.
double arena_scale(const Arena& arena);

// The loop shape, one control tick at a time: when this tick closes a loop of
// turn-backs on the way home, the time of the earlier turn-back.
struct TurnBacks {
    struct Place {
        Vec at;
        double t = 0;
        bool left = false; // the robot has been farther than `away` from it since
    };
    int object = -1; // the object carried in this return (-1: none)
    Phase before = Phase::Wander;
    std::vector<Place> places; // where this return was turned back
    double nearest = 0;        // after tick(): at a turn-back while carrying, the distance to the nearest place left before (inf: none)
    double nearest_t = 0;      // ... and when the robot was turned back there
    std::optional<double> tick(Phase phase, int held, Vec at, double t, double radius, double away);
};

class StuckMonitor : public Monitor {
public:
    StuckMonitor(const Arena& arena, const MissionOptions& opt, const Deliveries& deliveries)
        : Monitor("stuck", "no-stuck", "never confined, no turn-back loop"), arena_(arena),
          window_s_(opt.stuck_window_s * arena_scale(arena)), radius_(opt.stuck_radius * arena_scale(arena)),
          turn_back_radius_(opt.turn_back_radius), deliveries_(deliveries) {}
    void on_tick(const Tick& tick, MissionResult& res) override;
    double window_s() const { return window_s_; }
    double radius() const { return radius_; }

private:
    void check_confined(const Tick& tick, MissionResult& res);
    void observe_confined(const Tick& tick);

    const Arena& arena_;
    double window_s_;                       // MissionOptions::stuck_window_s, scaled to the arena
    double radius_;                         // MissionOptions::stuck_radius (dm), scaled to the arena
    double turn_back_radius_;               // MissionOptions::turn_back_radius (dm)
    const Deliveries& deliveries_;          // when the last delivery was
    std::deque<std::pair<double, Vec>> recent_; // (t, position) while not resting, once a second
    double next_sample_ = 0;                // when the next position sample is due
    TurnBacks turn_backs_;
    bool reported_ = false;
};

} // namespace forager::sim
