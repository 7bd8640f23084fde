#include "falsify/shrink.hpp"

#include <cmath>

#include "sim/scenario_writer.hpp"

namespace forager::falsify {
namespace {
// The search state: the best text so far and the missions left.
struct Shrinker {
    const sim::Space& space; // the space the violation came from
    const RunSettings& rs;   // chart and properties
    int property;            // the property that must still fail
    double duration_s;       // --time (0: the space's)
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

// Step 3's rounding, one group at a time: each length to whole centimetres
// (dm * 10), the heading to whole degrees.
void cm(double& dm) { dm = whole(dm * 10) / 10; }
using Rounding = void (*)(sim::Scenario&);
constexpr Rounding kRoundings[] = {
    [](sim::Scenario& sc) { cm(sc.arena.width), cm(sc.arena.height), cm(sc.arena.corner_radius); },
    [](sim::Scenario& sc) { cm(sc.arena.hive.center.x), cm(sc.arena.hive.center.y); },
    [](sim::Scenario& sc) {
        cm(sc.arena.robot_start.x), cm(sc.arena.robot_start.y);
        sc.arena.robot_heading = whole(sc.arena.robot_heading * 180 / sim::kPi) * sim::kPi / 180;
    },
    [](sim::Scenario& sc) {
        for (auto& b : sc.arena.obstacles) cm(b.center.x), cm(b.center.y), cm(b.half_w), cm(b.half_h);
    },
    [](sim::Scenario& sc) {
        for (auto& p : sc.arena.objects) cm(p.x), cm(p.y);
    },
};

// Rounds every group at once, else each group that keeps the failure.
bool rounder(Shrinker& s, std::string& text) {
    sim::Scenario all = sim::parse_scenario(text, s.space.name);
    for (Rounding r : kRoundings) r(all);
    const std::string all_text = sim::write_scenario(all);
    if (all_text == text) return false;
    if (s.keeps(all_text, text)) return true;
    bool changed = false;
    for (Rounding r : kRoundings) {
        sim::Scenario one = sim::parse_scenario(text, s.space.name);
        r(one);
        const std::string one_text = sim::write_scenario(one);
        if (one_text != text) changed = s.keeps(one_text, text) || changed;
    }
    return changed;
}

// A property violated at a moment (not judged at the end): the mission can end
// a few seconds after it, which makes the story shorter to replay and read.
bool end_soon_after(Shrinker& s, std::string& text) {
    const std::string& name = s.rs.properties[static_cast<std::size_t>(s.property)].name;
    if (name != "inside" && name != "no-stuck" && name != "released-at-home") return false;
    sim::Scenario sc = sim::parse_scenario(text, s.space.name);
    const double end = std::ceil(s.best.result.margin(name)->t) + 3;
    if (end >= sc.duration_s) return false;
    sc.duration_s = end;
    return s.keeps(sim::write_scenario(sc), text);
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
    return rounder(s, text) || changed;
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
    // Steps 2's ending and 3, together to a fixed point: a smaller layout can fail sooner.
    changed = out.listed;
    while (changed && s.left > 0) {
        const bool sooner = end_soon_after(s, out.text);
        changed = smaller_layout(s, out.text) || sooner;
    }
    out.minimal = s.left > 0;
    out.simulations = s.used;
    out.outcome = std::move(s.best);
    return out;
}

} // namespace forager::falsify
