#include "smc/rare_event.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "smc/batches.hpp"

namespace forager::smc {

std::size_t RareEventResult::missions() const {
    std::size_t n = samples;
    for (const auto& l : levels) n += l.missions;
    return n;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// `count` points from the model as it stands, each with its noise seed and
// likelihood ratio (the nominal density is 1 on the unit box).
std::vector<PointMission> draw(falsify::Proposer& model, std::size_t count, int stage) {
    std::vector<PointMission> out;
    while (out.size() < count)
        for (auto& u : model.next(count - out.size())) {
            PointMission m;
            m.stage = stage;
            m.index = out.size();
            m.weight = 1 / model.density(u);
            m.u = std::move(u);
            m.noise_seed = model.noise_seed();
            out.push_back(std::move(m));
        }
    return out;
}

// The estimate's points: defensive importance sampling (Hesterberg 1995). Each
// is drawn from the nominal box with chance `share`, else from the model, and
// weighed by the mixture's density, so no weight exceeds 1 / share and the
// estimate's variance is at most about 1 / share times plain Monte Carlo's,
// however badly the model fits.
std::vector<PointMission> draw_defensive(falsify::Proposer& model, std::uint64_t seed, std::size_t count, int stage, double share) {
    Rng coin = Rng::seeded(seed, 702);
    std::vector<PointMission> out;
    falsify::Proposer box(falsify::Method::Uniform, model.dims(), Rng::seeded(seed, 701));
    while (out.size() < count) {
        const bool from_box = coin.unit() < share;
        falsify::Proposer& source = from_box ? box : model;
        PointMission m;
        m.stage = stage;
        m.index = out.size();
        m.u = source.next(1).front();
        m.weight = 1 / (share + (1 - share) * model.density(m.u));
        m.noise_seed = source.noise_seed();
        m.estimate = true;
        out.push_back(std::move(m));
    }
    return out;
}

// Runs the missions whose slot `take` allows, telling `used` of each in
// order; the others stay invalid. False when the stop flag ended it early.
bool run(const std::vector<PointMission>& ms, const RareEventSettings& s, const PointFn& mission,
         const std::function<bool(std::size_t)>& take, std::vector<Outcome>& out) {
    out.assign(ms.size(), Outcome{false, false, kInf});
    const BatchEnd end = in_batches(
        ms.size(), s.jobs, s.stop, [&](std::size_t i) { if (take(i)) out[i] = mission(ms[i]); },
        [&](std::size_t i) {
            if (take(i) && s.used) s.used(ms[i], out[i]);
            return false;
        });
    return end != BatchEnd::Stopped;
}

// Phase 1, one CE level: run it, find its threshold, refit the model.
// False when the stop flag ended it early (the model is left as it was).
bool ce_level(falsify::Proposer& model, const RareEventSettings& s, const PointFn& mission, int stage, Level& l) {
    const std::vector<PointMission> ms = draw(model, s.population, stage);
    std::vector<Outcome> out;
    if (!run(ms, s, mission, [](std::size_t) { return true; }, out)) return false;
    l.missions = ms.size();
    std::vector<falsify::Point> points;
    std::vector<double> scores, weights, margins;
    for (std::size_t i = 0; i < ms.size(); ++i) {
        points.push_back(ms[i].u);
        weights.push_back(ms[i].weight);
        scores.push_back(out[i].valid ? out[i].score : kInf);
        if (!out[i].valid) continue;
        ++l.valid;
        if (out[i].holds) ++l.events; // the event (a ce-is query is <> EVENT); its margin is then < 0
        margins.push_back(out[i].score);
    }
    if (!margins.empty()) {
        std::sort(margins.begin(), margins.end());
        const auto k = static_cast<std::size_t>(std::ceil(s.rho * static_cast<double>(margins.size())));
        l.threshold = std::max(0.0, margins[std::max<std::size_t>(1, k) - 1]);
    } else {
        l.threshold = kInf;
    }
    model.tell(points, scores, weights);
    return true;
}

// Phase 2: the estimate over the shard's missions of the defensive mixture
// of the last model and the box (draw_defensive). The nominal density is 1 on the unit box, so (1/N) sum(w * event) is unbiased
// for the chance of "a world, and the event"; divided by the share of the box
// that is worlds (read off the first level, whose points are uniform) it is
// the chance among worlds, as forager sweep --space draws them. (The
// self-normalised sum(w * event) / sum(w) is not used: its denominator rests
// on the rare points far from the fitted model, whose weights are huge.)
void estimate(RareEventResult& r, const std::vector<PointMission>& ms, const std::vector<Outcome>& out, const RareEventSettings& s,
              const std::function<bool(std::size_t)>& mine) {
    double sum = 0, sum2 = 0, all = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ms.size(); ++i) {
        if (!mine(i)) continue;
        ++n;
        const double w = ms[i].weight;
        all += w;
        if (!out[i].valid) continue;
        ++r.valid;
        if (out[i].holds) { // a ce-is query is <> EVENT: its path formula is the event
            ++r.events;
            sum += w;
            sum2 += w * w;
        }
    }
    if (n == 0) return;
    const auto nd = static_cast<double>(n);
    r.mean_weight = all / nd;
    const double joint = sum / nd;                                          // P(world and event)
    const double joint_var = std::max(0.0, sum2 / nd - joint * joint) / nd; // of that mean
    const Level& first = r.levels.front();
    const double worlds = static_cast<double>(first.valid) / static_cast<double>(first.missions);
    if (worlds <= 0) return;
    const double worlds_var = worlds * (1 - worlds) / static_cast<double>(first.missions);
    r.estimate = joint / worlds;
    const double rel2 = (joint > 0 ? joint_var / (joint * joint) : 0) + worlds_var / (worlds * worlds);
    r.std_error = r.estimate * std::sqrt(rel2);
    const double z = stats::two_sided_z(s.confidence);
    r.interval = {std::max(0.0, r.estimate - z * r.std_error), std::min(1.0, r.estimate + z * r.std_error)};
    r.ess = sum2 > 0 ? sum * sum / sum2 : 0; // Kish's, over the events' weights
    const double plain = r.estimate * (1 - r.estimate) / static_cast<double>(r.valid);
    r.variance_ratio = r.std_error > 0 ? plain / (r.std_error * r.std_error) : 0;
}
} // namespace

RareEventResult rare_event(const RareEventSettings& s, const PointFn& mission) {
    falsify::CemSettings cem;
    cem.population = s.population;
    cem.elite = s.rho;
    cem.smoothing = s.smoothing;
    cem.min_sd = s.min_sd;
    cem.elite_at_or_below = 0; // every mission in which the event happened is elite
    falsify::Proposer model(falsify::Method::Cem, s.dims, Rng::seeded(s.seed, 700), cem);
    RareEventResult r;

    // Phase 1: levels toward the event, until one's threshold is 0.
    for (std::size_t stage = 0; stage < s.max_levels && !r.reached; ++stage) {
        Level l;
        if (!ce_level(model, s, mission, static_cast<int>(stage), l)) {
            r.interrupted = true;
            return r;
        }
        r.levels.push_back(l);
        r.reached = l.threshold <= 0;
    }

    // Phase 2: the estimate from the last model, the shard's share of it.
    const std::vector<PointMission> ms = draw_defensive(model, s.seed, s.samples, static_cast<int>(r.levels.size()), s.defensive);
    const auto mine = [&](std::size_t i) { return static_cast<int>(i % static_cast<std::size_t>(s.shard_count)) == s.shard_index - 1; };
    std::vector<Outcome> out;
    if (!run(ms, s, mission, mine, out)) {
        r.interrupted = true;
        return r;
    }
    for (std::size_t i = 0; i < ms.size(); ++i) r.samples += mine(i) ? 1 : 0;
    r.partial = s.shard_count > 1;
    estimate(r, ms, out, s, mine);
    return r;
}

} // namespace forager::smc
