#pragma once
// The invariants: properties of every single step, each declared once with
// its C++ predicate (forager's checker tests it on every explored edge) and
// its Promela expression (to_promela asserts it on every tick), so the two
// cannot drift apart.
#include <vector>

#include "verify/explore.hpp"

namespace forager::verify {

struct Invariant {
    const char* name;  // the check's name, e.g. "inv.rest-at-home"; promela_switch() makes its -D switch
    const char* title; // one line: what it promises
    const char* what;  // how a finding's summary opens: what the robot did
    // C++: whether the explored step e breaks it.
    bool (*broken)(const ChartFacts& f, const Graph& g, const Edge& e);
    // Promela: the same over a tick of robot() (before/leaf, fired, the inputs,
    // e_holding as updated), asserted false: assert(!(promela)).
    const char* promela;
};

// Every invariant, in the order the report lists them.
const std::vector<Invariant>& invariants();

} // namespace forager::verify
