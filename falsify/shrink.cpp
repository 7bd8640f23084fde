#include "falsify/shrink.hpp"

#include <cmath>

#include "sim/scenario_writer.hpp"

namespace forager::falsify {
namespace {
// The search state: the best text so far and the missions left.
struct Shrinker {
    const sim::Space& space;
    const RunSettings& rs;
    int property;
    double duration_s;
    int left;          // missions left in the budget
    int used = 0;      // missions run
    Outcome best;      // the current smallest failing world's mission

    // Runs `text`; true (and it becomes the best) if the property still fails.
    bool keeps(const std::string& text, std::string& best_text) {
        if (left <= 0) return false;
        --left;
        ++used;
        Outcome o = evaluate(text, space.name, rs);
        if (!fails(o, rs, property)) return false;
        best_text = text;
        best = std::move(o);
        return true;
    }
};

// Step 1: each dimension to its nominal value, else halfway there (three halvings).
bool toward_nominal(Shrinker& s, Candidate& c) {
    bool changed = false;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
        const auto& d = s.space.dims[i];
        double target = d.nominal;
        for (int step = 0; step < 4 && c.values[i] != target; ++step) {
            Candidate next = c;
            next.values[i] = d.integer ? std::round(target) : target;
            if (next.values[i] == c.values[i]) break;
            const auto text = try_candidate_text(s.space, next.values, c.seed, s.duration_s);
            if (text && s.keeps(*text, c.text)) {
                c.values[i] = next.values[i];
                changed = true;
                break;
            }
            target = (c.values[i] + target) / 2;
        }
    }
    return changed;
}

double whole(double v) { return std::round(v); }

// Step 3's rounding: every length of the layout to whole centimetres (dm * 10), the heading to whole degrees.
sim::Scenario rounded(sim::Scenario sc) {
    auto cm = [](double& dm) { dm = whole(dm * 10) / 10; };
    for (auto& b : sc.arena.obstacles) {
        cm(b.center.x), cm(b.center.y), cm(b.half_w), cm(b.half_h);
    }
    for (auto& p : sc.arena.objects) cm(p.x), cm(p.y);
    cm(sc.arena.robot_start.x), cm(sc.arena.robot_start.y), cm(sc.arena.hive.center.x), cm(sc.arena.hive.center.y);
    cm(sc.arena.width), cm(sc.arena.height), cm(sc.arena.corner_radius);
    sc.arena.robot_heading = whole(sc.arena.robot_heading * 180 / sim::kPi) * sim::kPi / 180;
    return sc;
}

// Step 3: drop objects and obstacles (last first), then round; repeated until nothing helps.
bool smaller_layout(Shrinker& s, std::string& text) {
    bool changed = false;
    const sim::Scenario sc = sim::parse_scenario(text, s.space.name);
    for (std::size_t k = sc.arena.objects.size(); k-- > 0;) {
        sim::Scenario next = sim::parse_scenario(text, s.space.name);
        if (k >= next.arena.objects.size()) continue;
        next.arena.objects.erase(next.arena.objects.begin() + static_cast<std::ptrdiff_t>(k));
        changed = s.keeps(sim::write_scenario(next), text) || changed;
    }
    for (std::size_t k = sc.arena.obstacles.size(); k-- > 0;) {
        sim::Scenario next = sim::parse_scenario(text, s.space.name);
        if (k >= next.arena.obstacles.size()) continue;
        next.arena.obstacles.erase(next.arena.obstacles.begin() + static_cast<std::ptrdiff_t>(k));
        changed = s.keeps(sim::write_scenario(next), text) || changed;
    }
    const std::string round_text = sim::write_scenario(rounded(sim::parse_scenario(text, s.space.name)));
    if (round_text != text) changed = s.keeps(round_text, text) || changed;
    return changed;
}

// The dimensions at whose both ends the failure stays.
std::vector<std::string> free_dimensions(Shrinker& s, const Candidate& c) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
        const auto& d = s.space.dims[i];
        if (d.lo == d.hi) continue;
        bool both = true;
        for (double end : {d.lo, d.hi}) {
            std::vector<double> v = c.values;
            v[i] = end;
            s.left = 1; // the explanation is not charged to the shrinking budget
            std::string ignored;
            Outcome keep = s.best;
            const auto text = try_candidate_text(s.space, v, c.seed, s.duration_s);
            both = both && text && s.keeps(*text, ignored);
            s.best = std::move(keep);
            if (!both) break;
        }
        if (both) out.push_back(d.key);
    }
    return out;
}
} // namespace

Shrunk shrink(const sim::Space& space, const RunSettings& rs, const Found& found, double duration_s, int budget) {
    Shrinker s{space, rs, found.property, duration_s, budget, 0, {}};
    Candidate c = found.candidate;
    s.best = evaluate(c.text, space.name, rs);
    // Step 1, to a fixed point.
    bool changed = true;
    while (changed && s.left > 0) changed = toward_nominal(s, c);
    Shrunk out;
    const int budget_left = s.left;
    out.free = free_dimensions(s, c);
    s.left = budget_left;
    // Step 2: the layout listed.
    out.text = c.text;
    out.listed = s.keeps(sim::write_scenario(sim::parse_scenario(c.text, space.name)), out.text);
    // Step 3, to a fixed point.
    changed = out.listed;
    while (changed && s.left > 0) changed = smaller_layout(s, out.text);
    out.minimal = s.left > 0;
    out.simulations = s.used;
    out.outcome = std::move(s.best);
    return out;
}

} // namespace forager::falsify
