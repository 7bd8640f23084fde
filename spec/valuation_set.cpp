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
        // Word i holds valuations 64i .. 64i + 63: a predicate of the six low
        // bits is one pattern in every word, a higher one all or nothing.
        const std::uint16_t b = bit(pred_named(e.atom));
        std::uint64_t low = 0;
        for (unsigned j = 0; j < 64; ++j)
            if (j & b) low |= std::uint64_t{1} << j;
        s.words_.resize(kWords);
        for (std::size_t i = 0; i < kWords; ++i) s.words_[i] = b < 64 ? low : ((i * 64) & b) ? ~std::uint64_t{0} : 0;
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
