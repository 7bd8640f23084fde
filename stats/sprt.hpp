#pragma once
// Wald's sequential probability ratio test for a Bernoulli rate: H0 p <= p0
// against H1 p >= p1 (p0 < p1; the indifference region between them), with
// the errors alpha = P(accept H1 | p0) and beta = P(accept H0 | p1). It reads
// one outcome at a time and decides as soon as the log likelihood ratio
// leaves (log(beta / (1 - alpha)), log((1 - beta) / alpha)).
#include <cstdint>

namespace forager::stats {

enum class Decision { Undecided, AcceptH0, AcceptH1 };

struct SprtSettings {
    double p0 = 0, p1 = 1;       // 0 <= p0 < p1 <= 1
    double alpha = 0.05, beta = 0.05; // in (0, 0.5)
};

class Sprt {
public:
    explicit Sprt(const SprtSettings& s); // throws std::invalid_argument on bad settings
    Decision add(bool event);            // the next outcome; once decided, the decision stays
    Decision decision() const { return decision_; }
    std::int64_t missions() const { return n_; } // outcomes read up to the decision
    std::int64_t events() const { return k_; }
    double llr() const { return llr_; }

    // Wald's approximation of the expected number of outcomes at rate p, from
    // the operating characteristic L(p) (the chance of accepting H0) and the
    // mean step E[z]: E[N] = (L(p) log B + (1 - L(p)) log A) / E[z]; where
    // E[z] = 0 (between p0 and p1), -log A log B / E[z^2].
    double expected_missions(double p) const;

private:
    SprtSettings s_;
    double up_, down_;        // log A, log B
    double step1_, step0_;    // the ratio's step for an event, for none
    double llr_ = 0;
    std::int64_t n_ = 0, k_ = 0;
    Decision decision_ = Decision::Undecided;
};

} // namespace forager::stats
