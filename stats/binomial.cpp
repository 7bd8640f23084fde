#include "stats/binomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>

namespace forager::stats {

Interval clopper_pearson(std::int64_t k, std::int64_t n, double confidence) {
    if (n <= 0 || k < 0 || k > n || !(confidence > 0 && confidence < 1))
        throw std::invalid_argument("clopper_pearson: needs 0 <= k <= n, n > 0 and 0 < confidence < 1");
    const double a = (1 - confidence) / 2;
    const auto kd = static_cast<double>(k), nd = static_cast<double>(n);
    Interval i;
    i.lo = k == 0 ? 0.0 : boost::math::ibeta_inv(kd, nd - kd + 1, a);
    i.hi = k == n ? 1.0 : boost::math::ibeta_inv(kd + 1, nd - kd, 1 - a);
    return i;
}

Interval wilson(std::int64_t k, std::int64_t n, double z) {
    if (n <= 0) return {0, 1};
    const auto nn = static_cast<double>(n);
    const double p = static_cast<double>(k) / nn;
    const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
    const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double two_sided_z(double confidence) {
    return boost::math::quantile(boost::math::normal(), 1 - (1 - confidence) / 2);
}

std::int64_t okamoto_missions(double epsilon, double confidence) {
    if (!(epsilon > 0 && epsilon < 1) || !(confidence > 0 && confidence < 1))
        throw std::invalid_argument("okamoto_missions: needs 0 < epsilon < 1 and 0 < confidence < 1");
    return static_cast<std::int64_t>(std::ceil(std::log(2 / (1 - confidence)) / (2 * epsilon * epsilon)));
}

double upper_tail(std::int64_t c, std::int64_t n, double p) {
    if (c <= 0) return 1;
    if (c > n) return 0;
    if (p <= 0) return 0;
    if (p >= 1) return 1;
    const boost::math::binomial_distribution<double> d(static_cast<double>(n), p);
    return boost::math::cdf(boost::math::complement(d, static_cast<double>(c - 1)));
}

double lower_tail(std::int64_t c, std::int64_t n, double p) {
    if (c < 0) return 0;
    if (c >= n) return 1;
    if (p <= 0) return 1;
    if (p >= 1) return 0;
    return boost::math::cdf(boost::math::binomial_distribution<double>(static_cast<double>(n), p), static_cast<double>(c));
}

namespace {
// The least c with P(X >= c | p0) <= alpha, and whether then P(X < c | p1) <= beta.
bool decides(std::int64_t n, double p0, double p1, double alpha, double beta, std::int64_t& c) {
    // The upper tail falls as c grows: bisect for its first c at or below alpha.
    std::int64_t lo = 0, hi = n + 1;
    while (lo < hi) {
        const std::int64_t mid = lo + (hi - lo) / 2;
        if (upper_tail(mid, n, p0) <= alpha) hi = mid;
        else lo = mid + 1;
    }
    c = lo;
    return lower_tail(c - 1, n, p1) <= beta;
}
} // namespace

FixedSample fixed_sample_size(double p0, double p1, double alpha, double beta) {
    if (!(p0 >= 0 && p0 < p1 && p1 <= 1) || !(alpha > 0 && alpha < 1) || !(beta > 0 && beta < 1))
        throw std::invalid_argument("fixed_sample_size: needs 0 <= p0 < p1 <= 1 and errors in (0, 1)");
    // A normal approximation places the search; the exact tails decide. The
    // binomial's lattice makes "decides" not quite monotone in n, so the scan
    // starts well below the approximation and goes up one n at a time.
    const double za = two_sided_z(1 - 2 * alpha), zb = two_sided_z(1 - 2 * beta);
    const double s = (za * std::sqrt(p0 * (1 - p0)) + zb * std::sqrt(p1 * (1 - p1))) / (p1 - p0);
    std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(0.5 * s * s));
    std::int64_t c = 0;
    while (!decides(n, p0, p1, alpha, beta, c)) ++n;
    // Go down while a smaller n still decides (the first n that does is the answer).
    while (n > 1) {
        std::int64_t c_down = 0;
        if (!decides(n - 1, p0, p1, alpha, beta, c_down)) break;
        --n;
        c = c_down;
    }
    return {n, c};
}

} // namespace forager::stats
