#pragma once
// Binomial statistics for rates measured over independent missions: the exact
// (Clopper-Pearson) and Wilson intervals, the Chernoff-Hoeffding (Okamoto)
// sample size and the fixed-sample test a sequential test is weighed against
// (docs/smc.md, "The statistics"). Boost.Math computes the distributions.
#include <cstdint>

namespace forager::stats {

struct Interval {
    double lo = 0, hi = 1;
};

// Two-sided interval at `confidence` (in (0, 1)) for k successes in n > 0 trials.
// Clopper-Pearson: the Beta quantiles; lo = 0 at k = 0, hi = 1 at k = n.
Interval clopper_pearson(std::int64_t k, std::int64_t n, double confidence);
// Wilson's score interval at the normal quantile z (1.96: the sweeps' 95%).
Interval wilson(std::int64_t k, std::int64_t n, double z);
// The normal quantile for a two-sided interval at `confidence`.
double two_sided_z(double confidence);

// Okamoto's bound (Chernoff-Hoeffding): n >= ln(2 / (1 - confidence)) / (2 epsilon^2)
// missions make P(|p_hat - p| > epsilon) <= 1 - confidence, whatever p is.
std::int64_t okamoto_missions(double epsilon, double confidence);

// P(X >= c) and P(X <= c) for X ~ Binomial(n, p).
double upper_tail(std::int64_t c, std::int64_t n, double p);
double lower_tail(std::int64_t c, std::int64_t n, double p);

// The fewest missions n, and the count c, for which "p >= p1 when at least c
// of n fail" has errors P(X >= c | p0) <= alpha and P(X < c | p1) <= beta
// (0 <= p0 < p1 <= 1): the fixed-sample test of the same hypotheses and errors.
struct FixedSample {
    std::int64_t missions = 0; // n
    std::int64_t reject_at = 0; // c
};
FixedSample fixed_sample_size(double p0, double p1, double alpha, double beta);

} // namespace forager::stats
