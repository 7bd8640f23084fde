#include "smc/sequential.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "smc/batches.hpp"

namespace forager::smc {
namespace {
// Reads outcomes in seed order until `enough(counts)` says so or
// max_missions are read; returns what was read. Outcome k (0-based) is
// mission seed_of(k).
template <class Enough, class SeedOf>
Counts run_sequence(const MissionFn& mission, const SequenceSettings& s, Enough&& enough, SeedOf&& seed_of) {
    Counts c;
    std::vector<Outcome> out(batch_size(s.jobs)); // one batch at a time
    const auto n = static_cast<std::size_t>(std::max<std::int64_t>(0, s.max_missions));
    const BatchEnd end = in_batches(
        n, s.jobs, s.stop, [&](std::size_t k) { out[k % out.size()] = mission(seed_of(k)); },
        [&](std::size_t k) {
            const Outcome& o = out[k % out.size()];
            ++c.missions;
            if (o.holds) ++c.holds;
            if (s.used) s.used(seed_of(k), o);
            return enough(c);
        });
    c.interrupted = end == BatchEnd::Stopped;
    return c;
}

template <class Enough>
Counts run_sequence(const MissionFn& mission, const SequenceSettings& s, Enough&& enough) {
    return run_sequence(mission, s, std::forward<Enough>(enough), [&](std::uint64_t k) { return s.first + k; });
}
} // namespace

stats::SprtSettings test_settings(const Query& q, double alpha, double beta, double delta) {
    const double d = delta > 0 ? delta : std::min(q.theta, 1 - q.theta) / 2;
    if (q.theta - d < 0 || q.theta + d > 1)
        throw std::invalid_argument("--delta " + std::to_string(d) + ": the indifference region [theta - delta, theta + delta] must lie within [0, 1]");
    const bool at_most = q.bound == Bound::AtMost;
    return {q.theta - d, q.theta + d, at_most ? beta : alpha, at_most ? alpha : beta};
}

bool query_holds(const Query& q, stats::Decision d) {
    return (d == stats::Decision::AcceptH1) == (q.bound == Bound::AtLeast);
}

TestResult sequential_test(const stats::SprtSettings& test, const MissionFn& mission, const SequenceSettings& s) {
    stats::Sprt sprt(test);
    TestResult r;
    r.counts = run_sequence(mission, s, [&](const Counts& c) {
        return sprt.add(c.holds > sprt.events()) != stats::Decision::Undecided;
    });
    r.decision = sprt.decision();
    return r;
}

Counts estimate(const EstimateSettings& e, const MissionFn& mission, const SequenceSettings& s) {
    return run_sequence(mission, s, [&](const Counts& c) {
        if (c.missions < e.min_missions) return false;
        if (e.relative <= 0) return true;
        if (c.holds == 0 || c.holds == c.missions) return false; // no estimate to be relative to yet
        const stats::Interval i = stats::clopper_pearson(c.holds, c.missions, e.confidence);
        const double p = static_cast<double>(c.holds) / static_cast<double>(c.missions);
        return std::max(p - i.lo, i.hi - p) <= e.relative * p;
    });
}

Counts run_shard(const MissionFn& mission, const SequenceSettings& s, int index, int count) {
    SequenceSettings mine = s;
    const auto offset = static_cast<std::int64_t>(index - 1);
    mine.max_missions = s.max_missions > offset ? (s.max_missions - offset + count - 1) / count : 0;
    const auto stride = static_cast<std::uint64_t>(count);
    return run_sequence(mission, mine, [](const Counts&) { return false; },
                        [&](std::uint64_t k) { return s.first + static_cast<std::uint64_t>(offset) + k * stride; });
}

} // namespace forager::smc
