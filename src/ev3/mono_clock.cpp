#include "ev3/mono_clock.hpp"

#include <cmath>
#include <ctime>

namespace forager::ev3 {

double mono_now() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void sleep_until(double t) {
    timespec ts{};
    const double whole = std::floor(t);
    ts.tv_sec = static_cast<time_t>(whole);
    ts.tv_nsec = static_cast<long>((t - whole) * 1e9);
    if (ts.tv_nsec > 999'999'999) ts.tv_nsec = 999'999'999;
    // Absolute: a late wake-up does not push every later tick back.
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

} // namespace forager::ev3
