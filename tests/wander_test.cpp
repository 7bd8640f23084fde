// forager's search strategies (WanderMode Ballistic, Persistent, Levy): each
// run and turn pattern is what docs/strategies.md says, and the paper's two
// modes draw as before.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "core/behaviors/advanced.hpp"
#include "core/behaviors/basic.hpp"

using namespace forager;

namespace {
// One wandering draw as the robot sees it: its powers and how long they last.
struct Draw {
    MotorCommand m;
    double s;
};

// The first n draws of a wandering robot, asked exactly when each draw ends.
std::vector<Draw> draws(const Params& p, std::uint64_t seed, int n) {
    general::Wandering w{Rng::seeded(seed, 1)};
    std::vector<Draw> out;
    double t = 0.0;
    for (int i = 0; i < n; ++i) {
        const MotorCommand m = w.act(t, p);
        out.push_back({m, w.next_draw_s - t});
        t = w.next_draw_s;
    }
    return out;
}

// The runs' durations among the draws (a run: both wheels at wander_run_power).
std::vector<double> runs(const std::vector<Draw>& d, const Params& p) {
    std::vector<double> out;
    for (const Draw& x : d)
        if (x.m == basic::forward(p.wander_run_power)) out.push_back(x.s);
    return out;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

double share_above(const std::vector<double>& v, double t) {
    double n = 0;
    for (double x : v) n += x > t ? 1 : 0;
    return n / static_cast<double>(v.size());
}

Params with(WanderMode m) {
    Params p;
    p.wander = m;
    return p;
}
} // namespace

TEST(Ballistic, RunsStraightAtOnePowerForever) {
    const Params p = with(WanderMode::Ballistic);
    general::Wandering w{Rng::seeded(7, 1)};
    for (int i = 0; i < 500; ++i) EXPECT_EQ(w.act(i * 0.37, p), basic::forward(p.wander_run_power));
}

TEST(Ballistic, SearchsAvoidsBounceAtADrawnPowerOthersDoNot) {
    const Params p = with(WanderMode::Ballistic);
    const Readings r;
    advanced::Behaviors b = advanced::Behaviors::seeded(5);
    std::set<int> edge_powers, obstacle_powers, carrying_powers;
    for (int i = 0; i < 4000; ++i) {
        b.enter(AdvancedBehavior::Search, Phase::Backoff, Predicates{}.set(Pred::edge, i % 2 == 0).set(Pred::touch, i % 2 == 1));
        b.enter(AdvancedBehavior::Search, Phase::Turn, Predicates{});
        const MotorCommand c = b.act(AdvancedBehavior::Search, Phase::Turn, r, 0, p);
        EXPECT_EQ(c.left, -c.right) << "a bounce turns in place";
        EXPECT_GE(std::abs(c.left), p.wander_bounce_min_power);
        EXPECT_LE(std::abs(c.left), p.wander_bounce_max_power);
        (i % 2 == 0 ? edge_powers : obstacle_powers).insert(c.left);
        b.enter(AdvancedBehavior::CollectObject, Phase::Turn, Predicates{});
        carrying_powers.insert(std::abs(b.act(AdvancedBehavior::CollectObject, Phase::Turn, r, 0, p).left));
    }
    // Every power of the range on both sides: 2 x 31 values.
    const auto span = static_cast<std::size_t>(2 * (p.wander_bounce_max_power - p.wander_bounce_min_power + 1));
    EXPECT_EQ(edge_powers.size(), span);
    EXPECT_EQ(obstacle_powers.size(), span);
    EXPECT_EQ(carrying_powers, std::set<int>{p.turn_power}) << "only Search's avoids bounce";
}

TEST(Ballistic, ThePapersModesTurnAtTurnPowerWithThePapersCoin) {
    // The side is still the top bit of one draw per turn, as Rng::coin was:
    // the paper's modes see exactly the same sides as before the bounce.
    for (WanderMode m : {WanderMode::MotorPower, WanderMode::RandomMoves}) {
        const Params p = with(m);
        general::Avoid a{"Avoid", Rng::seeded(11, 2)};
        a.bounces = true;
        Rng coin = Rng::seeded(11, 2);
        for (int i = 0; i < 200; ++i) {
            a.begin_turn();
            EXPECT_EQ(a.act(Phase::Turn, p), coin.coin() ? basic::turn_left(p.turn_power) : basic::turn_right(p.turn_power));
        }
    }
}

TEST(Persistent, RunsAreExponentialWithTheMean) {
    const Params p = with(WanderMode::Persistent);
    const std::vector<double> r = runs(draws(p, 3, 8000), p);
    ASSERT_EQ(r.size(), 4000u) << "runs and turns alternate";
    // Mean within 6% (its standard error is 1.6%); an exponential's
    // P(T > mean) = 1/e and P(T > 3 mean) = 0.050 (a fixed or a uniform
    // duration has 0 or 0.5 and 0; a power law far more in the tail).
    EXPECT_NEAR(mean(r), p.wander_run_mean_s, 0.06 * p.wander_run_mean_s);
    EXPECT_NEAR(share_above(r, p.wander_run_mean_s), std::exp(-1.0), 0.03);
    EXPECT_NEAR(share_above(r, 3 * p.wander_run_mean_s), std::exp(-3.0), 0.012);
}

TEST(Persistent, TurnsInPlaceByAUniformlyRandomAngle) {
    const Params p = with(WanderMode::Persistent);
    const std::vector<Draw> d = draws(p, 4, 4000);
    std::vector<double> left, right;
    for (std::size_t i = 1; i < d.size(); i += 2) {
        EXPECT_EQ(d[i - 1].m, basic::forward(p.wander_run_power)) << "draw " << i - 1 << " is a run";
        const MotorCommand c = d[i].m;
        ASSERT_TRUE(c == basic::turn_left(p.turn_power) || c == basic::turn_right(p.turn_power)) << "draw " << i;
        EXPECT_GE(d[i].s, 0.0);
        EXPECT_LT(d[i].s, p.wander_reorient_max_s);
        (c.left < 0 ? left : right).push_back(d[i].s);
    }
    // Both sides about equally; on each the duration (so the angle) uniform.
    EXPECT_NEAR(static_cast<double>(left.size()) / 2000.0, 0.5, 0.05);
    for (const auto* side : {&left, &right}) {
        EXPECT_NEAR(mean(*side), p.wander_reorient_max_s / 2, 0.05 * p.wander_reorient_max_s);
        EXPECT_NEAR(share_above(*side, 0.75 * p.wander_reorient_max_s), 0.25, 0.04);
    }
}

TEST(Levy, RunsFollowTheTruncatedPowerLaw) {
    const Params p = with(WanderMode::Levy);
    const std::vector<double> r = runs(draws(p, 5, 40000), p);
    ASSERT_EQ(r.size(), 20000u);
    const double lo = p.wander_levy_min_s, hi = p.wander_levy_max_s, a = p.wander_levy_alpha;
    for (double x : r) {
        ASSERT_GE(x, lo);
        ASSERT_LE(x, hi);
    }
    // P(T > t) of the truncated law, at t over two decades: the tail an
    // exponential of the same mean would not have.
    const double cut = std::pow(lo / hi, a);
    for (double t : {2.0, 4.0, 8.0, 16.0, 32.0}) {
        const double expected = (std::pow(t / lo, -a) - cut) / (1 - cut);
        EXPECT_NEAR(share_above(r, t), expected, 0.1 * expected + 0.002) << "t = " << t;
    }
    EXPECT_GT(share_above(r, 0.5 * hi), 0.0) << "the longest runs reach near the truncation";
}

TEST(Levy, TurnsLikePersistent) {
    const Params p = with(WanderMode::Levy);
    const std::vector<Draw> d = draws(p, 6, 200);
    for (std::size_t i = 1; i < d.size(); i += 2) {
        EXPECT_TRUE(d[i].m == basic::turn_left(p.turn_power) || d[i].m == basic::turn_right(p.turn_power));
        EXPECT_LT(d[i].s, p.wander_reorient_max_s);
    }
}

TEST(WanderModes, SameSeedSameWalkOtherSeedOther) {
    for (WanderMode m : {WanderMode::Persistent, WanderMode::Levy}) {
        const Params p = with(m);
        const std::vector<Draw> a = draws(p, 9, 100), b = draws(p, 9, 100), c = draws(p, 10, 100);
        bool differs = false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].m, b[i].m);
            EXPECT_EQ(a[i].s, b[i].s);
            differs = differs || a[i].s != c[i].s;
        }
        EXPECT_TRUE(differs);
    }
    // Ballistic's randomness is its bounces.
    const Params p = with(WanderMode::Ballistic);
    general::Avoid x{"Avoid", Rng::seeded(9, 2)}, y{"Avoid", Rng::seeded(9, 2)}, z{"Avoid", Rng::seeded(10, 2)};
    x.bounces = y.bounces = z.bounces = true;
    bool differs = false;
    for (int i = 0; i < 50; ++i) {
        x.begin_turn(), y.begin_turn(), z.begin_turn();
        EXPECT_EQ(x.act(Phase::Turn, p), y.act(Phase::Turn, p));
        differs = differs || !(x.act(Phase::Turn, p) == z.act(Phase::Turn, p));
    }
    EXPECT_TRUE(differs);
}

TEST(WanderModes, AWalkResumesOnTheClockAfterAnAvoid) {
    // Search leaves Wandering for its avoids; the draw under way ends when it
    // was due, and the walk goes on from the time it is called again.
    const Params p = with(WanderMode::Persistent);
    general::Wandering w{Rng::seeded(2, 1)};
    const MotorCommand run = w.act(0.0, p);
    const double end = w.next_draw_s;
    EXPECT_EQ(w.act(0.5 * end, p), run);
    const MotorCommand turn = w.act(end + 100.0, p);
    EXPECT_EQ(turn.left, -turn.right);
    EXPECT_GE(w.next_draw_s, end + 100.0);
}
