#pragma once
// A predicate expression (spec/bool_expr.hpp over core's predicate names)
// as the set of valuations where it holds: 2^16 bits, built with one word
// operation per 64 valuations, read with one bit test. What a mutant's guard
// and a requirement's condition are evaluated through.
#include <cstdint>
#include <vector>

#include "core/predicates.hpp"
#include "spec/bool_expr.hpp"

namespace forager::spec {

class ValuationSet {
public:
    // Throws std::invalid_argument on a name that is not a predicate.
    explicit ValuationSet(const BoolExpr& e);
    bool contains(Predicates v) const { return (words_[v.bits / 64] >> (v.bits % 64)) & 1u; }
    bool empty() const;
    ValuationSet& operator&=(const ValuationSet& o);

private:
    ValuationSet() = default;
    std::vector<std::uint64_t> words_;
    static ValuationSet of(const BoolExpr& e);
};

// The predicates an expression names.
std::uint16_t support_of(const BoolExpr& e);

} // namespace forager::spec
