#pragma once
// Scenario files (TOML): everything about the world a mission runs in. The
// chart under test is not part of it (controller and experiment kept apart).
// Lengths in the file are centimetres; the simulator works in decimetres.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/params.hpp"
#include "sim/arena.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

struct Scenario {
    Arena arena;
    Params params;
    RobotSpec robot;
    double duration_s = 1200;
};

// "file:line:col: message" — the whole what() is that one line.
struct ScenarioError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The paper's mission on built-in defaults, laid out from `seed`.
Scenario default_scenario(std::uint64_t seed);

// Parses a scenario; `name` is used in error messages. Keys left out keep
// their defaults; random obstacles and objects are laid out from the seed
// (the file's `seed`, or `seed_override` when given). Throws ScenarioError.
Scenario parse_scenario(std::string_view text, const std::string& name, const std::uint64_t* seed_override = nullptr);
Scenario load_scenario(const std::string& path, const std::uint64_t* seed_override = nullptr);

} // namespace forager::sim
