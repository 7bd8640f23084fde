#include "spec/valuation_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace forager::spec {
namespace {

constexpr std::size_t kWords = (std::size_t{1} << kPredCount) / 64;

Pred pred_named(const std::string& name) {
    for (Pred p : kAllPreds)
        if (name == pred_name(p)) return p;
    throw std::invalid_argument("unknown predicate '" + name + "'");
}

} // namespace

ValuationSet::ValuationSet(const BoolExpr& e) : words_(of(e).words_) {}

ValuationSet ValuationSet::of(const BoolExpr& e) {
    ValuationSet s;
    switch (e.op) {
    case BoolExpr::Op::atom: {
        const std::uint16_t b = bit(pred_named(e.atom));
        s.words_.assign(kWords, 0);
        for (unsigned v = 0; v < (1u << kPredCount); ++v)
            if (v & b) s.words_[v / 64] |= std::uint64_t{1} << (v % 64);
        return s;
    }
    case BoolExpr::Op::constant: s.words_.assign(kWords, e.value ? ~std::uint64_t{0} : 0); return s;
    case BoolExpr::Op::negation:
        s = of(e.kids[0]);
        for (auto& w : s.words_) w = ~w;
        return s;
    case BoolExpr::Op::conjunction:
    case BoolExpr::Op::disjunction:
        s = of(e.kids[0]);
        for (std::size_t k = 1; k < e.kids.size(); ++k) {
            const ValuationSet o = of(e.kids[k]);
            for (std::size_t i = 0; i < kWords; ++i)
                s.words_[i] = e.op == BoolExpr::Op::conjunction ? s.words_[i] & o.words_[i] : s.words_[i] | o.words_[i];
        }
        return s;
    }
    return s;
}

bool ValuationSet::empty() const {
    return std::all_of(words_.begin(), words_.end(), [](std::uint64_t w) { return w == 0; });
}

ValuationSet& ValuationSet::operator&=(const ValuationSet& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= o.words_[i];
    return *this;
}

std::uint16_t support_of(const BoolExpr& e) {
    std::uint16_t s = 0;
    for (const auto& a : atoms(e)) s = static_cast<std::uint16_t>(s | bit(pred_named(a)));
    return s;
}

} // namespace forager::spec
