#pragma once
// The chart as a Promela model for SPIN, written from the same ChartGraph
// (the same rows, guards and priorities) and the same environment assumptions
// as forager's own checker, so the two can be compared check by check.
//
// Compile-time switches (spin -D...): CHECK_CONFLICT and one CHECK_INV_* per
// invariant (verify/invariants.cpp) turn on that check's assertions; progress labels serve
// `-DNP ... ./pan -l` (livelock); the ltl blocks `deadlock`, `live_grasp`,
// `live_battery` serve `./pan -a -N NAME`.
#include <string>
#include <vector>

#include "core/chart.hpp"

namespace forager::verify {

std::string to_promela(const ChartGraph& g);

// The -D switch that enables an invariant's assertions, e.g. "CHECK_INV_REST_AT_HOME".
std::string promela_switch(const std::string& check_name);

} // namespace forager::verify
