#pragma once
// The paper's two strategy choices (section 4), spelt the same way by every
// command that offers them: --wander motor-power|random (or forager's
// ballistic|persistent|levy) and --exit-home backoff-turn|edge-follow. An option left out leaves the
// optional empty, so the scenario's or the default strategy stands.
#include <CLI/CLI.hpp>
#include <optional>

#include "core/params.hpp"

namespace forager::options {

// --wander: motor-power (the paper's final strategy), random (its first: forward/left/right moves), or
// forager's search strategies ballistic, persistent, levy (docs/strategies.md).
CLI::Option* add_wander_option(CLI::App& app, std::optional<WanderMode>& wander);

// --exit-home: backoff-turn (the paper's final strategy) or edge-follow (its first), which picks the
// chart's ExitHome submachine.
CLI::Option* add_exit_home_option(CLI::App& app, std::optional<ExitMode>& exit);

} // namespace forager::options
