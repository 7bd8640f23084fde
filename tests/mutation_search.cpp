// The variants that edit Search and its avoid submachines.
#include "mutation_variants.hpp"

namespace forager::mutation {

std::vector<Mutant> search_mutants() {
    return {
        mutant<LineRestartsBackoff>("line-restarts-backoff", {"unreachable", "inv.no-backoff-restart-by-edge"}),
        mutant<AvoidPingPong>("avoid-ping-pong", {"livelock"}),
        mutant<EdgeBeforeBattery>("edge-before-battery", {"inv.battery-heads-home"}),
    };
}

} // namespace forager::mutation
