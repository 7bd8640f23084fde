#pragma once
// Scenario files (TOML): everything about the world a mission runs in. The
// chart under test is not part of the world (controller and experiment kept
// apart); a scenario may name the chart it is meant for (`chart = "paper"`),
// which the commands run when no --chart is given.
// Lengths in the file are centimetres; the simulator works in decimetres.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/params.hpp"
#include "sim/arena.hpp"
#include "sim/mission.hpp"
#include "sim/robot.hpp"

namespace forager::sim {

struct Scenario {
    Arena arena;
    Params params;
    RobotSpec robot;
    double duration_s = 1200;
    Faults faults; // [faults]: what forager sim's fault options set (they override it)
    // The chart it was found with (falsify writes it): forager sim and sweep
    // run it when --chart is not given. "" for a world of any chart.
    std::string chart;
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

// Checks every key and value as parse_scenario does, but not how they fit
// together (a start, object or obstacle outside the area, thresholds that
// contradict each other, a random layout that does not fit): what a search
// space's ends must pass (sim/space.hpp). Throws ScenarioError.
void check_scenario_values(std::string_view text, const std::string& name);

// What a scenario key takes, as the reader reads it: search spaces ask it
// which keys a range may stand on and what shrinking moves toward.
struct KeyInfo {
    enum Type { unknown, number, integer, seed, other } type = unknown; // other: a string, boolean or table
    bool has_default = false; // the default scenario gives it a value ...
    double default_value = 0; // ... this one, in the file's units
};
// `key` is dotted, arrays of tables without an index: "arena.width_cm", "obstacle.x_cm".
KeyInfo scenario_key(const std::string& key);

} // namespace forager::sim
