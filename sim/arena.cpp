#include "sim/arena.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rng.hpp"

namespace forager::sim {

double line_distance(const Arena& a, Vec p) {
    // Signed distance to a rounded rectangle.
    const double r = a.corner_radius;
    const double qx = std::abs(p.x) - (a.width / 2 - r);
    const double qy = std::abs(p.y) - (a.height / 2 - r);
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - r;
}

Vec line_point(const Arena& a, double f) {
    const double r = a.corner_radius;
    const double hx = a.width / 2 - r, hy = a.height / 2 - r; // the corner arcs' centres
    const double arc = kPi / 2 * r;
    // Four legs from the bottom side's left end, counter-clockwise: a side, then the corner after it.
    struct Leg {
        Vec from, dir;
        double length;
        Vec corner;
        double angle; // where the corner's arc starts, seen from its centre
    };
    const Leg legs[4] = {{{-hx, -hy - r}, {1, 0}, 2 * hx, {hx, -hy}, -kPi / 2},
                         {{hx + r, -hy}, {0, 1}, 2 * hy, {hx, hy}, 0},
                         {{hx, hy + r}, {-1, 0}, 2 * hx, {-hx, hy}, kPi / 2},
                         {{-hx - r, hy}, {0, -1}, 2 * hy, {-hx, -hy}, kPi}};
    const double total = 4 * hx + 4 * hy + 4 * arc;
    // Measured from the bottom side's left end, the middle being where f = 0 stands.
    double s = f * total + hx;
    if (s >= total) s -= total;
    for (const Leg& l : legs) {
        if (s <= l.length) return {l.from.x + l.dir.x * s, l.from.y + l.dir.y * s};
        s -= l.length;
        if (s <= arc) {
            const double t = r > 0 ? l.angle + s / r : l.angle;
            return {l.corner.x + r * std::cos(t), l.corner.y + r * std::sin(t)};
        }
        s -= arc;
    }
    return {0, -hy - r}; // rounding past the last arc: the start again
}

bool inside(const Arena& a, Vec p, double margin) { return line_distance(a, p) <= -(a.line_width / 2 + margin); }

bool in_home_area(const Arena& a, Vec p) { return std::hypot(p.x - a.hive.center.x, p.y - a.hive.center.y) < a.home_radius; }

namespace {
double uniform(Rng& r, double lo, double hi) {
    return lo + (hi - lo) * r.unit();
}
double gap(Vec a, Vec b) { return std::hypot(a.x - b.x, a.y - b.y); }
} // namespace

void place_at_random(Arena& a, std::uint64_t seed, int obstacles, int objects, double obstacle_half) {
    Rng r = Rng::seeded(seed, 100);
    const Vec hive = a.hive.center;
    auto clear = [&](Vec p, double need) {
        if (gap(p, hive) < need + a.home_radius || gap(p, a.robot_start) < need + 1.5) return false;
        for (const auto& o : a.obstacles)
            if (gap(p, o.center) < need + std::hypot(o.half_w, o.half_h) + 0.2) return false;
        for (const auto& o : a.objects)
            if (gap(p, o) < need + 0.8) return false;
        return true;
    };
    const double hx = a.width / 2, hy = a.height / 2;
    // Give up on a layout that does not fit rather than loop for ever.
    for (int tries = 0; obstacles > 0; ++tries) {
        if (tries > 100000) throw std::invalid_argument("cannot place the obstacles apart inside the area");
        const Vec p{uniform(r, -hx, hx), uniform(r, -hy, hy)};
        // A random obstacle leaves a 20 cm lane along the line: room for the
        // robot to follow the line home past it (obstacle-near-line.toml is the
        // case where it does not).
        if (inside(a, p, obstacle_half * std::sqrt(2.0) + 2.0) && clear(p, obstacle_half * 1.5)) {
            a.obstacles.push_back({p, obstacle_half, obstacle_half, 1.0});
            --obstacles;
        }
    }
    for (int tries = 0; objects > 0; ++tries) {
        if (tries > 100000) throw std::invalid_argument("cannot place the objects apart inside the area");
        const Vec p{uniform(r, -hx, hx), uniform(r, -hy, hy)};
        if (inside(a, p, 0.6) && clear(p, a.object_radius)) {
            a.objects.push_back(p);
            --objects;
        }
    }
}

Arena default_arena(std::uint64_t seed) {
    Arena a;
    place_at_random(a, seed, 1, 9, 1.0);
    return a;
}

} // namespace forager::sim
