// forager smc's statistics on sources whose truth is known: Wald's test on a
// synthetic Bernoulli mission, the exact interval's coverage, Okamoto's bound,
// and importance sampling on a synthetic space with a closed-form chance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "smc/query.hpp"
#include "smc/rare_event.hpp"
#include "smc/sequential.hpp"
#include "stats/binomial.hpp"
#include "stats/sprt.hpp"

namespace forager {
namespace {

// A "mission" that fails with probability p, drawn from its seed (and the repetition).
smc::MissionFn bernoulli(double p, std::uint64_t rep) {
    return [p, rep](std::uint64_t seed) {
        Rng r = Rng::seeded(seed, 1000 + rep);
        return smc::Outcome{true, r.unit() < p, 0};
    };
}

struct ErrorRates {
    double accept_h1 = 0, accept_h0 = 0, undecided = 0, mean_missions = 0;
};

ErrorRates repeat_sprt(const stats::SprtSettings& t, double p, int reps) {
    ErrorRates e;
    for (int k = 0; k < reps; ++k) {
        smc::SequenceSettings s;
        s.first = 1;
        s.max_missions = 100000;
        const smc::TestResult r = smc::sequential_test(t, bernoulli(p, static_cast<std::uint64_t>(k)), s);
        (r.decision == stats::Decision::AcceptH1 ? e.accept_h1 : r.decision == stats::Decision::AcceptH0 ? e.accept_h0 : e.undecided) += 1.0 / reps;
        e.mean_missions += static_cast<double>(r.counts.missions) / reps;
    }
    return e;
}

// The observed rate of an error may exceed its bound by the repetitions' own
// sampling error only: three standard deviations of a binomial at the bound.
double allowance(double bound, int reps) { return bound + 3 * std::sqrt(bound * (1 - bound) / reps); }

TEST(Sprt, ErrorRatesAtTheIndifferenceRegionsEdgesAreWithinAlphaAndBeta) {
    const int reps = 1000;
    for (const stats::SprtSettings t : {stats::SprtSettings{0.03, 0.07, 0.05, 0.05}, stats::SprtSettings{0.2, 0.3, 0.01, 0.1}}) {
        const ErrorRates at_p0 = repeat_sprt(t, t.p0, reps);
        const ErrorRates at_p1 = repeat_sprt(t, t.p1, reps);
        EXPECT_LE(at_p0.accept_h1, allowance(t.alpha, reps)) << "alpha " << t.alpha;
        EXPECT_LE(at_p1.accept_h0, allowance(t.beta, reps)) << "beta " << t.beta;
        EXPECT_EQ(at_p0.undecided + at_p1.undecided, 0);
        // Far outside the region the test is nearly always right.
        EXPECT_GE(repeat_sprt(t, t.p0 / 3, 200).accept_h0, 0.99);
        EXPECT_GE(repeat_sprt(t, std::min(1.0, t.p1 * 2), 200).accept_h1, 0.99);
        // Wald's expected sample numbers are approximations (the overshoot is
        // ignored): within a fifth of the mean observed.
        const stats::Sprt formulas(t);
        EXPECT_NEAR(at_p0.mean_missions, formulas.expected_missions(t.p0), 0.2 * at_p0.mean_missions);
        EXPECT_NEAR(at_p1.mean_missions, formulas.expected_missions(t.p1), 0.2 * at_p1.mean_missions);
    }
}

// --alpha is the chance of a wrong "holds", --beta of a wrong "does not hold",
// for '<=' and '>=' alike: asymmetric errors show which is which.
TEST(Sprt, AlphaBoundsAWrongHoldsForEitherComparison) {
    const int reps = 1000;
    for (const char* query : {"Pr[<=60](<> escaped) <= 0.1", "Pr[<=60](<> escaped) >= 0.1"}) {
        const smc::Query q = smc::parse_query(query);
        const stats::SprtSettings t = smc::test_settings(q, 0.01, 0.2, 0);
        const bool at_most = q.bound == smc::Bound::AtMost;
        // Where "holds" is wrong: p beyond the region on the side that breaks the bound.
        const ErrorRates wrong_holds = repeat_sprt(t, at_most ? t.p1 : t.p0, reps);
        const double holds = at_most ? wrong_holds.accept_h0 : wrong_holds.accept_h1;
        EXPECT_LE(holds, allowance(0.01, reps)) << query;
        const ErrorRates wrong_fails = repeat_sprt(t, at_most ? t.p0 : t.p1, reps);
        const double fails = at_most ? wrong_fails.accept_h1 : wrong_fails.accept_h0;
        EXPECT_LE(fails, allowance(0.2, reps)) << query;
        EXPECT_GT(fails, allowance(0.01, reps)) << query << ": beta is not the looser error"; // the looser bound is used
        EXPECT_TRUE(smc::query_holds(q, at_most ? stats::Decision::AcceptH0 : stats::Decision::AcceptH1));
    }
}

TEST(Sprt, UsesFewerMissionsThanTheFixedSampleTestOfTheSameErrors) {
    const stats::SprtSettings t{0.01, 0.03, 0.05, 0.05};
    const stats::FixedSample f = stats::fixed_sample_size(t.p0, t.p1, t.alpha, t.beta);
    const stats::Sprt formulas(t);
    EXPECT_LT(formulas.expected_missions(t.p0), f.missions);
    EXPECT_LT(formulas.expected_missions(t.p1), f.missions);
}

TEST(Sprt, ZeroAtTheRegionsLowerEdgeDecidesOnOneEvent) {
    const stats::SprtSettings t{0, 0.02, 0.05, 0.05};
    stats::Sprt s(t);
    EXPECT_EQ(s.add(false), stats::Decision::Undecided);
    EXPECT_EQ(s.add(true), stats::Decision::AcceptH1);
    stats::Sprt quiet(t);
    std::int64_t n = 0;
    while (quiet.add(false) == stats::Decision::Undecided) ++n;
    EXPECT_EQ(n + 1, static_cast<std::int64_t>(std::ceil(std::log(0.05 / 0.95) / std::log(0.98))));
    EXPECT_DOUBLE_EQ(static_cast<double>(quiet.missions()), stats::Sprt(t).expected_missions(0));
}

TEST(FixedSample, IsTheFewestMissionsWhoseTailsMeetBothErrors) {
    for (const auto& [p0, p1] : {std::pair{0.01, 0.03}, std::pair{0.2, 0.3}, std::pair{0.0, 0.05}}) {
        const stats::FixedSample f = stats::fixed_sample_size(p0, p1, 0.05, 0.05);
        EXPECT_LE(stats::upper_tail(f.reject_at, f.missions, p0), 0.05);
        EXPECT_LE(stats::lower_tail(f.reject_at - 1, f.missions, p1), 0.05);
        // One mission fewer cannot meet both, whatever the count.
        bool smaller = false;
        for (std::int64_t c = 0; c <= f.missions; ++c)
            smaller |= stats::upper_tail(c, f.missions - 1, p0) <= 0.05 && stats::lower_tail(c - 1, f.missions - 1, p1) <= 0.05;
        EXPECT_FALSE(smaller) << p0 << " " << p1;
    }
}

// Coverage by simulation (the issue's test) and exactly (the sum over k).
TEST(ClopperPearson, CoversAtLeastItsConfidenceAtEveryRate) {
    const std::int64_t n = 200;
    const int reps = 4000;
    for (double p : {0.0, 0.001, 0.05, 0.5, 1.0}) {
        Rng r = Rng::seeded(7, 9);
        int covered = 0;
        for (int k = 0; k < reps; ++k) {
            std::int64_t x = 0;
            for (std::int64_t i = 0; i < n; ++i) x += r.unit() < p ? 1 : 0;
            const stats::Interval ci = stats::clopper_pearson(x, n, 0.95);
            covered += ci.lo <= p && p <= ci.hi ? 1 : 0;
        }
        EXPECT_GE(static_cast<double>(covered) / reps, 0.95 - 3 * std::sqrt(0.95 * 0.05 / reps)) << "p = " << p;
        double exact = 0;
        for (std::int64_t x = 0; x <= n; ++x) {
            const stats::Interval ci = stats::clopper_pearson(x, n, 0.95);
            if (ci.lo <= p && p <= ci.hi) exact += stats::upper_tail(x, n, p) - stats::upper_tail(x + 1, n, p);
        }
        EXPECT_GE(exact, 0.95 - 1e-12) << "p = " << p;
    }
}

TEST(Okamoto, SizesTheSampleFromTheBound) {
    EXPECT_EQ(stats::okamoto_missions(0.01, 0.95), 18445); // ceil(ln(40) / 0.0002)
    EXPECT_EQ(stats::okamoto_missions(0.05, 0.99), 1060);  // ceil(ln(200) / 0.005)
}

TEST(Estimate, SequentialToARelativeErrorStopsWhenTheExactIntervalIsThatNarrow) {
    smc::EstimateSettings e;
    e.relative = 0.2;
    smc::SequenceSettings s;
    s.max_missions = 1000000;
    const smc::Counts c = smc::estimate(e, bernoulli(0.1, 3), s);
    const stats::Interval ci = stats::clopper_pearson(c.holds, c.missions, 0.95);
    const double p = static_cast<double>(c.holds) / static_cast<double>(c.missions);
    EXPECT_LE(std::max(p - ci.lo, ci.hi - p), 0.2 * p);
    // ... and one mission earlier it was not: recount the first n - 1 outcomes.
    std::int64_t k = 0;
    const auto source = bernoulli(0.1, 3);
    for (std::uint64_t seed = 1; seed < static_cast<std::uint64_t>(c.missions); ++seed) k += source(seed).holds ? 1 : 0;
    const stats::Interval before = stats::clopper_pearson(k, c.missions - 1, 0.95);
    const double p_before = static_cast<double>(k) / static_cast<double>(c.missions - 1);
    EXPECT_GT(std::max(p_before - before.lo, before.hi - p_before), 0.2 * p_before);
    EXPECT_NEAR(p, 0.1, 0.03);
}

TEST(Sequence, ReadsOutcomesInSeedOrderWhateverTheThreads) {
    const stats::SprtSettings t{0.03, 0.07, 0.05, 0.05};
    smc::SequenceSettings one, four;
    one.max_missions = four.max_missions = 100000;
    four.jobs = 4;
    const smc::TestResult a = smc::sequential_test(t, bernoulli(0.05, 11), one);
    const smc::TestResult b = smc::sequential_test(t, bernoulli(0.05, 11), four);
    EXPECT_EQ(a.counts.missions, b.counts.missions);
    EXPECT_EQ(a.counts.holds, b.counts.holds);
    EXPECT_EQ(a.decision, b.decision);
}

// A synthetic space: two coordinates, the event when both exceed 0.99
// (chance 1e-4 exactly under the uniform box), the margin the larger shortfall.
smc::Outcome corner(const smc::PointMission& m) {
    const double score = std::max(0.99 - m.u[0], 0.99 - m.u[1]);
    return {true, score < 0, score};
}

smc::RareEventSettings corner_settings(std::uint64_t seed) {
    smc::RareEventSettings s;
    s.dims = 2;
    s.population = 500;
    s.samples = 2000;
    s.seed = seed;
    return s;
}

TEST(RareEvent, ImportanceSamplingCoversAKnownChanceWithFiftyTimesFewerMissions) {
    const double p = 1e-4;
    int covered = 0;
    const int runs = 40;
    for (int k = 1; k <= runs; ++k) {
        const smc::RareEventResult r = smc::rare_event(corner_settings(static_cast<std::uint64_t>(k)), corner);
        ASSERT_TRUE(r.reached);
        covered += r.interval.lo <= p && p <= r.interval.hi ? 1 : 0;
        // Plain Monte Carlo's missions for the relative error this run reached,
        // against every mission this run used (its CE levels included).
        const double rel = r.std_error / r.estimate;
        const double plain = (1 - p) / (p * rel * rel);
        EXPECT_GE(plain / static_cast<double>(r.missions()), 50) << "seed " << k;
    }
    // The normal interval is asymptotic: nominally 95%, at least 85% here.
    EXPECT_GE(covered, static_cast<int>(0.85 * runs));
}

TEST(RareEvent, TheSameSeedGivesTheSameEstimateOnAnyNumberOfThreads) {
    smc::RareEventSettings s = corner_settings(5);
    const smc::RareEventResult a = smc::rare_event(s, corner);
    s.jobs = 3;
    const smc::RareEventResult b = smc::rare_event(s, corner);
    EXPECT_EQ(a.estimate, b.estimate);
    EXPECT_EQ(a.std_error, b.std_error);
    EXPECT_EQ(a.levels.size(), b.levels.size());
}

TEST(Query, ParsesUppaalsFormAndNamesTheColumnAtFault) {
    const smc::Query q = smc::parse_query("Pr[<=1560](<> escaped) <= 0.02");
    EXPECT_EQ(q.horizon_s, 1560);
    EXPECT_EQ(q.event, "escaped");
    EXPECT_EQ(q.property, "inside");
    EXPECT_EQ(q.bound, smc::Bound::AtMost);
    EXPECT_EQ(smc::format_query(q), "Pr[<=1560](<> escaped) <= 0.02");
    EXPECT_EQ(smc::parse_query("Pr[<=60]([] no-stuck)>=0.9").event, "stuck");
    EXPECT_EQ(smc::parse_query("Pr[<=60](<> home>=3)").home_at_least, 3);
    EXPECT_TRUE(smc::parse_query("Pr[<=60]([] !all_home)").always);
    for (const char* bad : {"Pr[<=0](<> escaped)", "Pr[<=60](<> escape)", "Pr[<=60](<> escaped) <= 1", "Pr[<=60](<> escaped) < 0.1",
                            "Pr[<=60] escaped", "Pr[<=60](<> home>=0)", "Pr[<=60](<> escaped) <= 0.1 x", "Pr[<=nan](<> escaped)"}) {
        try {
            smc::parse_query(bad);
            ADD_FAILURE() << bad;
        } catch (const smc::QueryError& e) {
            EXPECT_NE(std::string(e.what()).find("column "), std::string::npos) << e.what();
        }
    }
}

TEST(Query, ReadsTheFormulaFromAMissionRecord) {
    const auto rec = nlohmann::json::parse(R"({"delivered": 9, "objects": 9, "failures": [{"kind": "lost", "t": 3}],
                                               "margins": {"no-loss": -0.5, "inside": 0.4}})");
    EXPECT_TRUE(smc::path_holds(smc::parse_query("Pr[<=9](<> lost)"), rec));
    EXPECT_FALSE(smc::path_holds(smc::parse_query("Pr[<=9]([] no-loss)"), rec));
    EXPECT_TRUE(smc::path_holds(smc::parse_query("Pr[<=9]([] inside)"), rec));
    EXPECT_TRUE(smc::path_holds(smc::parse_query("Pr[<=9](<> all_home)"), rec));
    EXPECT_FALSE(smc::path_holds(smc::parse_query("Pr[<=9](<> home>=10)"), rec));
    EXPECT_EQ(smc::event_margin(smc::parse_query("Pr[<=9](<> lost)"), rec), -0.5);
}

} // namespace
} // namespace forager
