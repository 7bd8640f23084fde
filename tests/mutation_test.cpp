// The checker must report each deliberately broken variant of the `fixed`
// chart under the check that the break violates (tests/mutation_variants.hpp).
#include <gtest/gtest.h>

#include "mutation_variants.hpp"

using namespace forager::mutation;

TEST(Mutation, ControlHoldsEverywhere) {
    const auto r = check_of<Control>("control");
    EXPECT_TRUE(r.holds()) << ::testing::PrintToString(violated(r));
}

TEST(Mutation, DroppedGuardTermIsAConflict) {
    const auto v = violated(check_of<DroppedTerm>("dropped-term"));
    EXPECT_TRUE(has(v, "conflict")) << ::testing::PrintToString(v);
}

TEST(Mutation, SwappedTargetWandersWithTheObject) {
    const auto v = violated(check_of<SwappedTarget>("swapped-target"));
    EXPECT_TRUE(has(v, "inv.no-wander-holding")) << ::testing::PrintToString(v);
    EXPECT_TRUE(has(v, "live.grasp-released")) << ::testing::PrintToString(v);
}
