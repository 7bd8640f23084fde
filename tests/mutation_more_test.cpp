// The checker must report each deliberately broken variant of the `fixed`
// chart under the check that the break violates (tests/mutation_variants.hpp).
#include <gtest/gtest.h>

#include "mutation_variants.hpp"

using namespace forager::mutation;

TEST(Mutation, RemovedExitIsADeadlock) {
    const auto v = violated(check_of<RemovedExit>("removed-exit"));
    EXPECT_TRUE(has(v, "deadlock")) << ::testing::PrintToString(v);
}

TEST(Mutation, OverlappingGuardsAreAConflict) {
    const auto v = violated(check_of<Overlap>("overlap"));
    EXPECT_TRUE(has(v, "conflict")) << ::testing::PrintToString(v);
}
