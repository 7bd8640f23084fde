#pragma once
// The chart as a Promela model for SPIN, written from the same ChartGraph
// (the same rows, guards and priorities) and the same environment assumptions
// as forager's own checker, so the two can be compared check by check.
//
// Compile-time switches (spin -D...): CHECK_CONFLICT and one CHECK_INV_* per
// invariant (verify/invariants.cpp) turn on that check's assertions; progress labels serve
// `-DNP ... ./pan -l` (livelock); the ltl blocks `deadlock`, `live_grasp`,
// `live_battery` serve `./pan -a -N NAME`; CHECK_REQUIREMENTS adds one ltl
// claim per requirement (requirement_claim).
#include <string>
#include <vector>

#include "core/chart.hpp"

namespace forager::verify {

std::string to_promela(const ChartGraph& g);

// The -D switch that enables an invariant's assertions, e.g. "CHECK_INV_REST_AT_HOME".
std::string promela_switch(const std::string& check_name);

// The ltl claim of a requirement (verify/requirements.hpp), e.g. "req_search_avoid_edge"
// for "search.avoid-edge": the model carries one per requirement, with its flag,
// under -DCHECK_REQUIREMENTS (`./pan -a -N req_search_avoid_edge`).
std::string requirement_claim(const std::string& id);
// Its flag, "rq_search_avoid_edge": true on a tick that breaks it. With
// -DCHECK_REQUIREMENT_ASSERTS as well, every flag is asserted false, so that
// one `./pan -c0` run names each requirement broken ("assertion violated !(rq_...)").
std::string requirement_flag(const std::string& id);

} // namespace forager::verify
