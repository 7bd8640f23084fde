#pragma once
// Where a falsification trial looks next: points of the unit box [0, 1]^d
// (one coordinate per dimension of the space), proposed in batches so a batch
// runs in parallel, and told their scores (a mission's least margin: lower is
// closer to a violation) so the next batch can learn from them.
//   corners  FalCAuN's order: the box's extreme corners first (all low, all
//            high, each dimension alone high, each alone low), then uniform.
//   uniform  independent uniform points: the baseline every falsifier reports.
//   cem      the cross-entropy method: a normal per coordinate, truncated to
//            [0, 1], refitted to the best fifth of each generation's worlds,
//            at least two (docs/falsify.md, Methods). forager smc's rare-event
//            estimate fits the same model, weighted by likelihood ratios, and
//            reads its density (docs/smc.md).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace forager::falsify {

enum class Method { Corners, Uniform, Cem };
const char* method_name(Method m);
std::optional<Method> method_from(const std::string& name);

using Point = std::vector<double>; // in [0, 1]^d

struct CemSettings {
    std::size_t population = 16; // points per generation
    double elite = 0.2;          // the share of a generation the model is refitted to
    double smoothing = 0.7;      // new model = smoothing * elite fit + (1 - smoothing) * old
    double min_sd = 0.05;        // keeps a little exploration in every coordinate
    // Every point scoring at or below this is elite too, however many there are
    // (forager smc: 0, all failures; falsify: -infinity, the best share only).
    double elite_at_or_below = -1e300;
};

class Proposer {
public:
    Proposer(Method method, std::size_t dims, Rng rng, CemSettings cem = {});
    // The next points to run, at most `room` of them (room > 0).
    std::vector<Point> next(std::size_t room);
    // Their scores, in the order proposed. `weights` (one per point, or empty
    // for all 1) weigh the elite in the refit: forager smc's likelihood ratios.
    void tell(const std::vector<Point>& points, const std::vector<double>& scores, const std::vector<double>& weights = {});

    // The density at `u` of the model the next points are drawn from: 1 (the
    // uniform box) before cem's first refit, else the product of the truncated
    // normals. Corners and uniform: 1.
    double density(const Point& u) const;

    std::size_t dims() const { return dims_; }

    // A point's noise seed, drawn from the same stream in proposal order (a
    // world's layout and noise belong to its point); below 10^9, short to
    // read in a file header and to type.
    std::uint64_t noise_seed() { return 1 + rng_.next() % 999999999ULL; }

private:
    Point uniform_point();
    Point corner(std::size_t k) const; // the k-th structured corner
    Point gaussian_point(); // the model's draw: each coordinate redrawn until it lies in [0, 1]

    Method method_;                 // what it proposes
    std::size_t dims_;              // coordinates per point
    Rng rng_;                       // the trial's stream
    CemSettings cem_;               // cem: its settings
    std::size_t proposed_ = 0;     // points proposed so far
    std::vector<double> mean_, sd_; // cem: the sampling model
    bool fitted_ = false;          // cem: refitted at least once (before: the uniform box)
};

} // namespace forager::falsify
