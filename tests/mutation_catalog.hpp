#pragma once
// The deliberately broken variants of the `fixed` chart (mutation_variants.hpp),
// compiled once into the forager_mutants library and run by the checker's
// mutation tests and by the SPIN cross-check.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/chart.hpp"

namespace forager::mutation {

struct Mutant {
    const char* name;                         // "dropped-term"
    std::vector<std::string> breaks;          // the checks it violates, exactly, in report order
    std::function<std::unique_ptr<Chart>()> make; // a new instance of the variant
};

// Every variant, the control (the shipped table, breaking nothing) first.
const std::vector<Mutant>& mutants();
// The one named `name`; throws std::out_of_range if none is.
const Mutant& mutant_named(const std::string& name);

// The variants of each file (mutation_top.cpp, mutation_home.cpp, mutation_search.cpp).
std::vector<Mutant> top_mutants();
std::vector<Mutant> home_mutants();
std::vector<Mutant> search_mutants();

} // namespace forager::mutation
