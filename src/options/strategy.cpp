#include "options/strategy.hpp"

#include <string>
#include <vector>

namespace forager::options {

CLI::Option* add_wander_option(CLI::App& app, std::optional<WanderMode>& wander) {
    return app
        .add_option_function<std::string>(
            "--wander", [&wander](const std::string& v) { wander = v == "random" ? WanderMode::RandomMoves : WanderMode::MotorPower; },
            "strategy: motor-power (the paper's final, default) or random (forward/left/right moves, its first)")
        ->check(CLI::IsMember({"motor-power", "random"}));
}

CLI::Option* add_exit_home_option(CLI::App& app, std::optional<ExitMode>& exit) {
    const std::string edge_follow = exit_mode_name(ExitMode::EdgeFollow);
    return app
        .add_option_function<std::string>(
            "--exit-home",
            [&exit, edge_follow](const std::string& v) { exit = v == edge_follow ? ExitMode::EdgeFollow : ExitMode::BackoffTurn; },
            "leaving home: backoff-turn (the paper's final strategy, default) or edge-follow (its first: follow the "
            "line away for exit_follow_s)")
        ->check(CLI::IsMember(std::vector<std::string>{exit_mode_name(ExitMode::BackoffTurn), edge_follow}));
}

} // namespace forager::options
