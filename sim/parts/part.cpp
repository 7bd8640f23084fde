#include "sim/parts/part.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace forager::sim {

namespace {
// A violated margin is at least this far below 0, so that it prints negative
// at three decimals; an unviolated one is not below 0 (the sign is the failure's).
constexpr double kViolated = 0.001;
} // namespace

Monitor::Monitor(const char* kind, const char* property, const char* why_fine) : kind_(kind), property_(property) {
    const auto same = [](const char* a, const char* b) { return a == nullptr ? b == nullptr : b != nullptr && std::strcmp(a, b) == 0; };
    const auto& kinds = failure_kinds();
    if (std::none_of(kinds.begin(), kinds.end(), [&](const FailureKind& k) { return same(k.kind, kind) && same(k.property, property); }))
        throw std::logic_error(std::string("monitor '") + kind + "' is not a row of sim::failure_kinds()");
    margin_.property = property ? property : "";
    margin_.value = 1;
    margin_.why = why_fine;
}

void Monitor::report(MissionResult& res, double t, Vec at, std::string why) {
    res.failures.push_back({kind_, t, at.x, at.y, std::move(why)});
    if (failures_++ == 0) first_ = res.failures.back();
}

void Monitor::on_end(MissionResult& res) {
    finish(res);
    if (!property_) return;
    Margin m = margin_;
    if (failures_ > 0 && m.value >= 0) { // violated at a moment the running value did not go below 0
        m.t = first_.t;
        m.x = first_.x;
        m.y = first_.y;
        m.why = first_.why.empty() ? first_.kind : first_.why;
    }
    m.value = failures_ > 0 ? std::min(m.value, -kViolated) : std::max(m.value, 0.0);
    const auto slot = std::find_if(res.margins.begin(), res.margins.end(), [&](const Margin& x) { return x.property == m.property; });
    if (slot == res.margins.end()) res.margins.push_back(std::move(m));
    else *slot = std::move(m);
}

} // namespace forager::sim
