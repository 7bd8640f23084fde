#pragma once
// The run loop's clock: CLOCK_MONOTONIC, which no clock adjustment moves.
namespace forager::ev3 {

// Seconds since an arbitrary start.
double mono_now();
// Sleeps until mono_now() >= t; returns early when a signal arrives, so a
// stop request is seen at once.
void sleep_until(double t);

} // namespace forager::ev3
