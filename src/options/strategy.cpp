#include "options/strategy.hpp"

#include <string>
#include <utility>
#include <vector>

namespace forager::options {

CLI::Option* add_wander_option(CLI::App& app, std::optional<WanderMode>& wander) {
    // The paper's two first, in the order the help and a bad value's message list them.
    static const std::vector<std::pair<std::string, WanderMode>> modes{{"motor-power", WanderMode::MotorPower},
                                                                       {"random", WanderMode::RandomMoves},
                                                                       {"ballistic", WanderMode::Ballistic},
                                                                       {"persistent", WanderMode::Persistent},
                                                                       {"levy", WanderMode::Levy}};
    std::vector<std::string> names;
    for (const auto& m : modes) names.push_back(m.first);
    const auto set = [&wander](const std::string& v) {
        for (const auto& m : modes)
            if (m.first == v) wander = m.second;
    };
    return app
        .add_option_function<std::string>(
            "--wander", set,
            "strategy: motor-power (the paper's final, default), random (forward/left/right moves, its first), "
            "ballistic (straight runs, a random bounce at the line), persistent (exponential runs, random turns) "
            "or levy (truncated power-law runs, random turns); docs/strategies.md")
        ->check(CLI::IsMember(names));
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
