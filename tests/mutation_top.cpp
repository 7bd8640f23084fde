// The variants that edit one row of fixed's top-level table: guards and targets.
#include "mutation_variants.hpp"

namespace forager::mutation {

std::vector<Mutant> top_mutants() {
    return {
        mutant<Control>("control", {}),
        mutant<DroppedTerm>("dropped-term", {"conflict"}),
        mutant<Overlap>("overlap", {"conflict"}),
        mutant<SwappedTarget>("swapped-target", {"unreachable", "inv.no-wander-holding", "live.grasp-released"}),
    };
}

} // namespace forager::mutation
