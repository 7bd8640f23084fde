#include "sim/arena.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace forager::sim {

double line_distance(const Arena& a, Vec p) {
    // Signed distance to a rounded rectangle.
    const double r = a.corner_radius;
    const double qx = std::abs(p.x) - (a.width / 2 - r);
    const double qy = std::abs(p.y) - (a.height / 2 - r);
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - r;
}

bool inside(const Arena& a, Vec p, double margin) { return line_distance(a, p) <= -(a.line_width / 2 + margin); }

namespace {
double uniform(Rng& r, double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(r.next() >> 11) / static_cast<double>(1ULL << 53);
}
double gap(Vec a, Vec b) { return std::hypot(a.x - b.x, a.y - b.y); }
} // namespace

Arena default_arena(std::uint64_t seed) {
    Arena a;
    Rng r = Rng::seeded(seed, 100);
    const Vec hive = a.hive.center;
    auto clear = [&](Vec p, double need) {
        if (gap(p, hive) < need + a.home_radius || gap(p, a.robot_start) < need + 1.5) return false;
        for (const auto& o : a.obstacles)
            if (gap(p, o.center) < need + 1.6) return false;
        for (const auto& o : a.objects)
            if (gap(p, o) < need + 0.8) return false;
        return true;
    };
    while (a.obstacles.empty()) {
        const Vec p{uniform(r, -7, 7), uniform(r, -4, 4.5)};
        if (clear(p, 1.0)) a.obstacles.push_back({p, 1.0, 1.0});
    }
    while (a.objects.size() < 9) {
        const Vec p{uniform(r, -8, 8), uniform(r, -5, 5)};
        if (inside(a, p, 0.6) && clear(p, a.object_radius)) a.objects.push_back(p);
    }
    return a;
}

} // namespace forager::sim
