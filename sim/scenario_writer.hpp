#pragma once
// A scenario written out as a scenario file: every key the reader knows,
// obstacles and objects listed (no random layout left), so the file alone
// is the world. forager falsify writes its shrunk scenarios this way.
#include <string>

#include "sim/scenario.hpp"

namespace forager::sim {

// The scenario as TOML that parse_scenario reads back to the same world
// (each number with 17 significant digits; lengths in centimetres).
// `header` (comment lines, each starting with '#') goes first.
std::string write_scenario(const Scenario& sc, const std::string& header = "");

} // namespace forager::sim
