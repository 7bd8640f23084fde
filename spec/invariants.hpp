#pragma once
// The invariants: properties of every single step, each declared once with
// its C++ predicate over a step (forager's checker tests it on every explored
// edge, the run-time monitors on every tick of a real run) and its Promela
// expression (to_promela asserts it on every tick), so they cannot drift apart.
#include <vector>

#include "spec/step.hpp"

namespace forager::spec {

struct Invariant {
    const char* name;  // the check's name, e.g. "inv.rest-at-home"; promela_switch() makes its -D switch
    const char* title; // one line: what it promises
    const char* what;  // how a finding's summary opens: what the robot did
    // C++: whether the step breaks it.
    bool (*broken)(const Step& s);
    // Promela: the same over a tick of robot() (before/leaf, fired, the inputs,
    // e_holding as updated), asserted false: assert(!(promela)).
    const char* promela;
};

// Every invariant, in the order the report lists them.
const std::vector<Invariant>& invariants();

} // namespace forager::spec
