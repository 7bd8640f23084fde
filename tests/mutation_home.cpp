// The variants that break the way home and the stay there: removed rows and
// swapped negotiators.
#include "mutation_variants.hpp"

namespace forager::mutation {

std::vector<Mutant> home_mutants() {
    return {
        mutant<RemovedExit>("removed-exit", {"deadlock"}),
        mutant<ReturnKeepsGoing>("return-keeps-going", {"live.battery-stops-home"}),
        mutant<ReopenHolding>("reopen-holding", {"inv.release-at-hive"}),
        mutant<NightRestsAway>("night-rests-away", {"inv.rest-at-home"}),
        mutant<LostWhilePressed>("lost-while-pressed", {"conflict"}),
        mutant<AlignBackToHoming>("align-back-to-homing", {"unreachable"}),
    };
}

} // namespace forager::mutation
