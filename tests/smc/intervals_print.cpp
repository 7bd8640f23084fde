// Prints forager's binomial intervals for the (k, n, confidence) lines on
// stdin, one "k n confidence cp_lo cp_hi" line each at full precision, for
// tests/smc/scipy_intervals_test.py to compare with scipy's.
#include <cstdio>
#include <iostream>

#include "stats/binomial.hpp"

int main() {
    long long k = 0, n = 0;
    double confidence = 0;
    while (std::cin >> k >> n >> confidence) {
        const forager::stats::Interval i = forager::stats::clopper_pearson(k, n, confidence);
        std::printf("%lld %lld %.17g %.17g %.17g\n", k, n, confidence, i.lo, i.hi);
    }
    return 0;
}
