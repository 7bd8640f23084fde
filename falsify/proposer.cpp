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
        // The mean lies in [0, 1] (an average of points there), so at least
        // about half of the draws land inside: the loop ends quickly.
        do p[i] = mean_[i] + gaussian(rng_, sd_[i]);
        while (p[i] < 0 || p[i] > 1);
    }
    return p;
}

namespace {
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
} // namespace

double Proposer::density(const Point& u) const {
    if (method_ != Method::Cem || !fitted_) return 1;
    double d = 1;
    for (std::size_t i = 0; i < dims_; ++i) {
        const double z = (u[i] - mean_[i]) / sd_[i];
        const double mass = normal_cdf((1 - mean_[i]) / sd_[i]) - normal_cdf(-mean_[i] / sd_[i]);
        d *= std::exp(-0.5 * z * z) / (sd_[i] * std::sqrt(2 * sim::kPi)) / mass;
    }
    return d;
}

std::vector<Point> Proposer::next(std::size_t room) {
    std::vector<Point> batch;
    const std::size_t want = method_ == Method::Cem ? cem_.population : kBatch;
    const std::size_t corners = dims_ == 0 ? 1 : 2 + 2 * dims_;
    while (batch.size() < std::min(want, room)) {
        if (method_ == Method::Corners && proposed_ < corners)
            batch.push_back(corner(proposed_));
        else if (method_ == Method::Cem && fitted_)
            batch.push_back(gaussian_point());
        else
            batch.push_back(uniform_point()); // cem's first generation is uniform
        ++proposed_;
    }
    return batch;
}

void Proposer::tell(const std::vector<Point>& points, const std::vector<double>& scores, const std::vector<double>& weights) {
    if (method_ != Method::Cem || points.empty()) return;
    // Refit the model to the elite: the lowest scores (closest to a violation).
    // Only points that were worlds and ran: no world and not run score infinity.
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < points.size(); ++k)
        if (std::isfinite(scores[k])) order.push_back(k);
    if (order.size() < 2) return; // too few to fit: keep the model
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
    const auto wanted = static_cast<std::size_t>(cem_.elite * static_cast<double>(order.size()));
    std::size_t elite = std::min(order.size(), std::max<std::size_t>(2, wanted));
    while (elite < order.size() && scores[order[elite]] <= cem_.elite_at_or_below) ++elite;
    const auto weight = [&](std::size_t k) { return weights.empty() ? 1.0 : weights[order[k]]; };
    double total = 0;
    for (std::size_t k = 0; k < elite; ++k) total += weight(k);
    if (!(total > 0)) return;
    for (std::size_t i = 0; i < dims_; ++i) {
        double mean = 0, var = 0;
        for (std::size_t k = 0; k < elite; ++k) mean += weight(k) * points[order[k]][i];
        mean /= total;
        for (std::size_t k = 0; k < elite; ++k) var += weight(k) * (points[order[k]][i] - mean) * (points[order[k]][i] - mean);
        const double sd = std::sqrt(var / total);
        mean_[i] = cem_.smoothing * mean + (1 - cem_.smoothing) * mean_[i];
        sd_[i] = std::max(cem_.min_sd, cem_.smoothing * sd + (1 - cem_.smoothing) * sd_[i]);
    }
    fitted_ = true;
}

} // namespace forager::falsify
