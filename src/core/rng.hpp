#pragma once
// A small seeded generator (SplitMix64) with its own integer mapping, so the
// same seed gives the same draws on every compiler and standard library.
#include <cmath>
#include <cstdint>

namespace forager {

struct Rng {
    std::uint64_t state = 0;

    // `stream` separates generators seeded from the same seed.
    static Rng seeded(std::uint64_t seed, std::uint64_t stream) {
        Rng r{seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1))};
        r.next();
        return r;
    }
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    // Uniform in [lo, hi] (hi >= lo).
    int uniform(int lo, int hi) {
        const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
        return lo + static_cast<int>(next() % span);
    }
    bool coin() { return (next() >> 63) != 0; }
    // Uniform in [0, 1): the top 53 bits, exactly scaled.
    double unit() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
};

// Normal with mean 0 and deviation sd (Box-Muller, one draw of the pair), so
// the simulator's noise and every sampler get the same draws everywhere.
inline double gaussian(Rng& r, double sd) {
    if (sd <= 0) return 0;
    const double u1 = (static_cast<double>(r.next() >> 11) + 1.0) / 9007199254740993.0; // in (0, 1]: log is finite
    const double u2 = r.unit();
    return sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * 3.14159265358979323846 * u2); // pi: sim::kPi, which core cannot include
}

} // namespace forager
