#include "sim/monitors/escaped.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace forager::sim {
namespace {
// std::hypot of x, y >= 0, without the call when one is 0: hypot(x, +-0) is
// fabs(x) (C99 Annex F), so the value is the same bit for bit. A body corner
// is in the rectangle's corner region (both positive) only near its corners.
double hypot_fast(double x, double y) { return y == 0 ? std::fabs(x) : x == 0 ? std::fabs(y) : std::hypot(x, y); }
} // namespace

double corner_depth(Pose at, double hl, double hw, double half_w, double half_h) {
    const double c = std::cos(at.heading), s = std::sin(at.heading);
    double best = -1e300;
    for (const double u : {hl, -hl})
        for (const double v : {hw, -hw}) {
            // The rectangle's signed distance at the corner, turned inward.
            const double qx = std::abs(at.x + c * u - s * v) - half_w;
            const double qy = std::abs(at.y + s * u + c * v) - half_h;
            const double sdf = hypot_fast(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
            best = std::max(best, -sdf);
        }
    return best;
}

EscapedMonitor::EscapedMonitor(double grace_s, const Arena& arena, const RobotSpec& robot)
    : Monitor("escaped", "inside", "always a body length inside the line's outer edge"), grace_s_(grace_s),
      half_w_(arena.width / 2 + arena.line_width / 2), half_h_(arena.height / 2 + arena.line_width / 2),
      half_l_(robot.length / 2), half_b_(robot.width / 2) {}

bool EscapedMonitor::on_step(const Step& step, MissionResult& res) {
    // This step's depth; its sign is World::escaped's (the body's exact overlap).
    const bool out = step.world.escaped();
    // A robot that has not moved (it rests a quarter of the mission) keeps its depth.
    const Pose& p = step.pose;
    if (!(p.x == depth_at_.x && p.y == depth_at_.y && p.heading == depth_at_.heading)) {
        depth_ = corner_depth(p, half_l_, half_b_, half_w_, half_h_);
        depth_at_ = p;
    }
    const double depth = depth_;
    const double d = out ? std::min(depth, -1e-9) : std::max(depth, 0.0);
    if (!out) outside_since_ = -1;
    else if (outside_since_ < 0) outside_since_ = step.t;

    // The window: every step from the latest one at least grace_s ago.
    const double t = step.t;
    window_.push_back(t);
    while (window_.size() >= 2 && t - window_[1] >= grace_s_) window_.pop_front();
    while (!maxima_.empty() && maxima_.back().second <= d) maxima_.pop_back();
    maxima_.push_back({t, d});
    while (maxima_.front().first < window_.front()) maxima_.pop_front();
    if (t - window_.front() < grace_s_) return false; // not grace_s into the mission yet

    // Its largest depth below 0: outside all the time since outside_since_, at least grace_s.
    const double value = maxima_.front().second / (2 * half_l_);
    if (value < 0) {
        observe(value, outside_since_, Vec{step.pose.x, step.pose.y}, [&] {
            char why[96];
            std::snprintf(why, sizeof why, "wholly outside the line's outer edge for %.1f s", t - outside_since_);
            return std::string(why);
        });
        report(res, outside_since_, step.pose);
        return true;
    }
    observe(value, t, Vec{step.pose.x, step.pose.y}, [&] {
        char why[96];
        std::snprintf(why, sizeof why, "at most %.1f cm inside the line's outer edge for %.1f s", maxima_.front().second * 10, grace_s_);
        return std::string(why);
    });
    return false;
}

} // namespace forager::sim
