#pragma once
// Shrinking a violation, as property-based testing shrinks a failing input:
// each step keeps a smaller or rounder world only while the same property
// still fails under the same noise seed.
//   1. every dimension of the space toward its nominal value (all the way, or
//      by halves);
//   2. the layout written out (obstacles and objects listed, no random layout),
//      and a failure at a moment (inside, no-stuck, released-at-home) ends the
//      mission 3 s after it;
//   3. objects dropped, obstacles dropped, positions and sizes rounded to whole
//      centimetres and the heading to whole degrees (all at once, else group
//      by group: the arena, the hive, the start, the obstacles, the objects).
// After step 1, each range is tried at both of its ends with the others at the
// shrunk point (the layout still drawn from the seed): those at which the
// failure stays are printed as free (Hypothesis's "explain" phase).
#include <string>
#include <vector>

#include "falsify/evaluate.hpp"
#include "falsify/trial.hpp"
#include "sim/space.hpp"

namespace forager::falsify {

struct Shrunk {
    std::string text;              // the shrunk scenario
    bool listed = false;           // its layout is listed (step 2 kept the failure)
    bool minimal = false;          // every step was tried and none helped: "locally minimal", else "budget exhausted"
    int simulations = 0;           // missions run to shrink and explain
    std::vector<std::string> free; // ranges at both of whose ends it still fails, around the point of step 1 (before the layout was listed)
    Outcome outcome;               // the shrunk scenario's mission
    const char* status() const {
        if (!minimal) return "budget exhausted";
        return listed ? "locally minimal" : "locally minimal in the space's ranges (its layout could not be listed: drawn from the seed)";
    }
};

// `property` indexes rs.properties; `budget` bounds the shrinking missions
// (the explanation's two per dimension come on top).
Shrunk shrink(const sim::Space& space, const RunSettings& rs, const Found& found, double duration_s, int budget);

} // namespace forager::falsify
