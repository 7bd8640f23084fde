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
    std::optional<double> tick(Phase phase, int held, Vec at, double t, double radius, double away);
};

class StuckMonitor : public Monitor {
public:
    StuckMonitor(const Arena& arena, const MissionOptions& opt, const Deliveries& deliveries)
        : Monitor("stuck"), arena_(arena), window_s_(opt.stuck_window_s), radius_(opt.stuck_radius),
          turn_back_radius_(opt.turn_back_radius), deliveries_(deliveries) {}
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    void check_confined(const Tick& tick, MissionResult& res);

    const Arena& arena_;
    double window_s_;                       // MissionOptions::stuck_window_s
    double radius_;                         // MissionOptions::stuck_radius (dm)
    double turn_back_radius_;               // MissionOptions::turn_back_radius (dm)
    const Deliveries& deliveries_;          // when the last delivery was
    std::deque<std::pair<double, Vec>> recent_; // (t, position) while not resting, once a second
    double next_sample_ = 0;                // when the next position sample is due
    TurnBacks turn_backs_;
    bool reported_ = false;
};

} // namespace forager::sim
