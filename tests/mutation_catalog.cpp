// The list of every variant, gathered from the files that compile them.
#include "mutation_catalog.hpp"

#include <stdexcept>

namespace forager::mutation {

const std::vector<Mutant>& mutants() {
    static const std::vector<Mutant> all = [] {
        std::vector<Mutant> v;
        for (auto part : {top_mutants, home_mutants, search_mutants})
            for (auto& m : part()) v.push_back(std::move(m));
        return v;
    }();
    return all;
}

const Mutant& mutant_named(const std::string& name) {
    for (const auto& m : mutants())
        if (m.name == name) return m;
    throw std::out_of_range("no mutant named " + name);
}

} // namespace forager::mutation
