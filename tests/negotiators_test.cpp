// Each negotiator's truth table against the paper's sentence, over every
// valuation of the predicates. The lambdas are the sentences in plain C++.
#include <gtest/gtest.h>

#include <functional>

#include "statecharts/negotiators.hpp"

using namespace forager;
namespace N = forager::negotiators;

namespace {
struct World {
    bool obj, edge, touch, hive, batt_low, work_over;
};
World world(Predicates p) {
    return {p[Pred::obj], p[Pred::edge], p[Pred::touch], p[Pred::hive], p[Pred::batt_low], p[Pred::work_over]};
}

template <class Neg>
void expect_truth_table(const std::function<bool(const World&)>& sentence) {
    for (unsigned bits = 0; bits < (1u << kPredCount); ++bits) {
        const Predicates p{static_cast<std::uint16_t>(bits)};
        ASSERT_EQ(Neg::expr::eval(p), sentence(world(p))) << Neg::name << " at " << to_string(p);
    }
}
} // namespace

TEST(Negotiators, N1WandersWhenNothingHappens) {
    // "no object has been found, no edge detected, no obstacle detected, work
    // time is not over, and low battery has not been detected"
    expect_truth_table<N::N1>([](const World& w) {
        return !w.obj && !w.edge && !w.touch && !w.work_over && !w.batt_low;
    });
}

TEST(Negotiators, N2StopsWanderingOnAnyEvent) {
    // "object is found, edge detected, obstacle detected, end of work time, or low battery"
    expect_truth_table<N::N2>([](const World& w) {
        return w.obj || w.edge || w.touch || w.work_over || w.batt_low;
    });
}

TEST(Negotiators, N2IsTheNegationOfN1) {
    for (unsigned bits = 0; bits < (1u << kPredCount); ++bits) {
        const Predicates p{static_cast<std::uint16_t>(bits)};
        EXPECT_NE(N::N1::expr::eval(p), N::N2::expr::eval(p));
    }
}

TEST(Negotiators, N3ReturnsHome) {
    // "the object is found, work time is over, or a low battery is detected"
    expect_truth_table<N::N3>([](const World& w) { return w.obj || w.work_over || w.batt_low; });
}

TEST(Negotiators, N4LiteralJoinsTheNegationsWithOr) {
    // "the object has not found, work time is not over, or the low battery is not detected"
    expect_truth_table<N::paper::N4>([](const World& w) { return !w.obj || !w.work_over || !w.batt_low; });
}

TEST(Negotiators, N5LiteralSaysWorkTimeIsNotOver) {
    // "the object is found, work time is not over, or a low battery is detected"
    expect_truth_table<N::paper::N5>([](const World& w) { return w.obj || !w.work_over || w.batt_low; });
}

TEST(Negotiators, N6LiteralJoinsTheNegationsWithOr) {
    // "the object has not found, work time is not over, or the low battery is not detected"
    expect_truth_table<N::paper::N6>([](const World& w) { return !w.obj || !w.work_over || !w.batt_low; });
}

TEST(Negotiators, N7ExitsHomeOrAvoidsTheObstacle) {
    // "detects a hive and the working time is not over ... or when touch sensor detects a collision"
    expect_truth_table<N::N7>([](const World& w) { return (w.hive && !w.work_over) || w.touch; });
}

TEST(Negotiators, N8LiteralRestsWhenTheHiveIsNotDetected) {
    // "does not detect a hive, the working time is over, and touch sensor does not detect a collision"
    expect_truth_table<N::paper::N8>([](const World& w) { return !w.hive && w.work_over && !w.touch; });
}

TEST(Negotiators, FixedReadingsFollowTheBulletList) {
    expect_truth_table<N::fixed::N4>([](const World& w) { return !w.work_over && !w.batt_low; });
    expect_truth_table<N::fixed::N5>([](const World& w) { return w.obj || w.work_over || w.batt_low; });
    expect_truth_table<N::fixed::N6>([](const World& w) { return !w.obj && !w.work_over && !w.batt_low; });
    expect_truth_table<N::fixed::N7>([](const World& w) { return !w.work_over; });
    expect_truth_table<N::fixed::N8>([](const World& w) { return w.hive && w.work_over; });
}

TEST(Negotiators, PrintAsTheyEvaluate) {
    using forager::expr::to_string;
    EXPECT_EQ(to_string<N::N3::expr>(), "obj || work_over || batt_low");
    EXPECT_EQ(to_string<N::N7::expr>(), "(hive && !work_over) || touch");
    EXPECT_EQ(to_string<N::paper::N8::expr>(), "!hive && work_over && !touch");
    using G = forager::expr::all<forager::expr::obj, forager::expr::Ref<N::N3>>;
    EXPECT_EQ(to_string<G>(), "obj && N3");
    EXPECT_EQ(to_string<G>(forager::expr::Style::expanded), "obj && (obj || work_over || batt_low)");
    EXPECT_STREQ(forager::expr::first_named<G>::value, "N3");
    EXPECT_EQ(G::support, bit(Pred::obj) | bit(Pred::work_over) | bit(Pred::batt_low));
}
