#include "falsify/proposer.hpp"

#include <algorithm>
#include <cmath>

#include "sim/arena.hpp"

namespace forager::falsify {
namespace {
constexpr std::size_t kBatch = 8; // corners and uniform: points per batch
}

const char* method_name(Method m) {
    switch (m) {
    case Method::Corners: return "corners";
    case Method::Uniform: return "uniform";
    case Method::Cem: return "cem";
    }
    return "?";
}

std::optional<Method> method_from(const std::string& name) {
    for (Method m : {Method::Corners, Method::Uniform, Method::Cem})
        if (name == method_name(m)) return m;
    return std::nullopt;
}

Proposer::Proposer(Method method, std::size_t dims, Rng rng, CemSettings cem)
    : method_(method), dims_(dims), rng_(rng), cem_(cem), mean_(dims, 0.5), sd_(dims, 0.5) {}

Point Proposer::uniform_point() {
    Point p(dims_);
    for (auto& x : p) x = rng_.unit();
    return p;
}

// 0: all low, 1: all high, then each dimension alone high, then each alone low.
Point Proposer::corner(std::size_t k) const {
    Point p(dims_, k == 1 ? 1.0 : 0.0);
    if (k < 2) return p;
    const std::size_t i = (k - 2) % dims_;
    const bool alone_high = k - 2 < dims_;
    std::fill(p.begin(), p.end(), alone_high ? 0.0 : 1.0);
    p[i] = alone_high ? 1.0 : 0.0;
    return p;
}

Point Proposer::gaussian_point() {
    Point p(dims_);
    for (std::size_t i = 0; i < dims_; ++i) {
        // Box-Muller from the project's generator: the same draws everywhere.
        const double u1 = std::max(rng_.unit(), 1e-300), u2 = rng_.unit();
        const double z = std::sqrt(-2 * std::log(u1)) * std::cos(2 * sim::kPi * u2);
        p[i] = std::clamp(mean_[i] + sd_[i] * z, 0.0, 1.0);
    }
    return p;
}

std::vector<Point> Proposer::next(std::size_t room) {
    std::vector<Point> batch;
    const std::size_t want = method_ == Method::Cem ? cem_.population : kBatch;
    const std::size_t corners = dims_ == 0 ? 1 : 2 + 2 * dims_;
    while (batch.size() < std::min(want, room)) {
        if (method_ == Method::Corners && proposed_ < corners)
            batch.push_back(corner(proposed_));
        else if (method_ == Method::Cem && generation_ > 0)
            batch.push_back(gaussian_point());
        else
            batch.push_back(uniform_point()); // cem's first generation is uniform
        ++proposed_;
    }
    return batch;
}

void Proposer::tell(const std::vector<Point>& points, const std::vector<double>& scores) {
    if (method_ != Method::Cem || points.empty()) return;
    ++generation_;
    // Refit the model to the elite: the lowest scores (closest to a violation).
    // Only points that were worlds and ran: no world and not run score infinity.
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < points.size(); ++k)
        if (std::isfinite(scores[k])) order.push_back(k);
    if (order.size() < 2) return; // too few to fit: keep the model
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
    const auto wanted = static_cast<std::size_t>(cem_.elite * static_cast<double>(order.size()));
    const std::size_t elite = std::min(order.size(), std::max<std::size_t>(2, wanted));
    for (std::size_t i = 0; i < dims_; ++i) {
        double mean = 0, var = 0;
        for (std::size_t k = 0; k < elite; ++k) mean += points[order[k]][i];
        mean /= static_cast<double>(elite);
        for (std::size_t k = 0; k < elite; ++k) var += (points[order[k]][i] - mean) * (points[order[k]][i] - mean);
        const double sd = std::sqrt(var / static_cast<double>(elite));
        mean_[i] = cem_.smoothing * mean + (1 - cem_.smoothing) * mean_[i];
        sd_[i] = std::max(cem_.min_sd, cem_.smoothing * sd + (1 - cem_.smoothing) * sd_[i]);
    }
}

} // namespace forager::falsify
