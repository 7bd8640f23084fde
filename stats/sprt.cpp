#include "stats/sprt.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace forager::stats {
namespace {
// log(a / b) with log(0) = -infinity, so p0 = 0 or p1 = 1 decide on one outcome.
double log_ratio(double a, double b) {
    if (a <= 0) return -std::numeric_limits<double>::infinity();
    if (b <= 0) return std::numeric_limits<double>::infinity();
    return std::log(a / b);
}
} // namespace

Sprt::Sprt(const SprtSettings& s) : s_(s) {
    if (!(s.p0 >= 0 && s.p0 < s.p1 && s.p1 <= 1) || !(s.alpha > 0 && s.alpha < 0.5) || !(s.beta > 0 && s.beta < 0.5))
        throw std::invalid_argument("sprt: needs 0 <= p0 < p1 <= 1 and alpha, beta in (0, 0.5)");
    up_ = std::log((1 - s.beta) / s.alpha);
    down_ = std::log(s.beta / (1 - s.alpha));
    step1_ = log_ratio(s.p1, s.p0);
    step0_ = log_ratio(1 - s.p1, 1 - s.p0);
}

Decision Sprt::add(bool event) {
    if (decision_ != Decision::Undecided) return decision_;
    ++n_;
    if (event) ++k_;
    llr_ += event ? step1_ : step0_;
    if (llr_ >= up_) decision_ = Decision::AcceptH1;
    else if (llr_ <= down_) decision_ = Decision::AcceptH0;
    return decision_;
}

double Sprt::expected_missions(double p) const {
    // p0 = 0 or p1 = 1: one outcome of the other kind decides, and the test is
    // a run of m outcomes of one kind, whose expected length is exact.
    if (s_.p0 == 0) { // an event accepts H1; m quiet missions accept H0
        const double m = std::ceil(down_ / step0_);
        return p <= 0 ? m : (1 - std::pow(1 - p, m)) / p;
    }
    if (s_.p1 == 1) { // a quiet mission accepts H0; m events accept H1
        const double m = std::ceil(up_ / step1_);
        return p >= 1 ? m : (1 - std::pow(p, m)) / (1 - p);
    }
    const double mean = p * step1_ + (1 - p) * step0_;
    if (std::abs(mean) < 1e-12) {
        const double square = p * step1_ * step1_ + (1 - p) * step0_ * step0_;
        return -up_ * down_ / square;
    }
    // The operating characteristic: L(p) = (A^h - 1) / (A^h - B^h), with h != 0
    // solving p (p1/p0)^h + (1-p) ((1-p1)/(1-p0))^h = 1, found by bisection.
    const auto moment = [&](double h) { return p * std::exp(h * step1_) + (1 - p) * std::exp(h * step0_) - 1; };
    double lo = mean > 0 ? -50.0 : 1e-9, hi = mean > 0 ? -1e-9 : 50.0; // h has the sign opposite to E[z]
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        // moment(h) < 0 between 0 and the root, > 0 beyond it
        if ((moment(mid) < 0) == (mean > 0)) hi = mid; else lo = mid;
    }
    const double h = (lo + hi) / 2;
    const double ah = std::exp(h * up_), bh = std::exp(h * down_);
    const double accept_h0 = (ah - 1) / (ah - bh);
    return (accept_h0 * down_ + (1 - accept_h0) * up_) / mean;
}

} // namespace forager::stats
