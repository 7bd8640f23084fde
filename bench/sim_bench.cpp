// sim_bench: how much faster than real time a mission runs, beside the same
// world stepped by Box2D alone (no controller, no sensors): the ceiling.
// One core, headless. Usage: build/release/sim_bench [missions=20] [repeats=3]
// Each seed's runs are timed back to back and the fastest of `repeats` counts,
// so a noisy machine disturbs the ratio less than the absolute figures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "core/controller.hpp"
#include "sim/mission.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"
#include "statecharts/charts.hpp"

using namespace forager;
using Clock = std::chrono::steady_clock;

namespace {
double fastest(int repeats, const std::function<void()>& run) {
    double best = 1e300;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        run();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

// The motor commands the fixed controller chose, one per physics step, so the
// bare replay moves the same bodies into the same contacts.
std::vector<MotorCommand> record_commands(const sim::Scenario& sc) {
    std::vector<MotorCommand> commands;
    Controller controller(make_chart("fixed"), sc.params);
    sim::World world(sc.arena, sc.robot, sc.params.seed);
    MotorCommand cmd;
    double t = 0, next_control = 0;
    while (t < sc.duration_s && !world.escaped()) {
        if (t + 1e-9 >= next_control) {
            cmd = controller.tick(world.sense(), t);
            next_control += 0.02;
        }
        world.step(1.0 / 60, cmd);
        commands.push_back(cmd);
        t += 1.0 / 60;
    }
    return commands;
}
} // namespace

int main(int argc, char** argv) {
    const int missions = argc > 1 ? std::atoi(argv[1]) : 20;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    if (missions <= 0 || repeats <= 0) {
        std::fprintf(stderr, "sim_bench: missions and repeats must be positive numbers\n");
        return 2;
    }
    struct Total { double sim_s = 0, wall_s = 0; };
    Total fixed, paper, bare;
    for (int seed = 1; seed <= missions; ++seed) {
        const sim::Scenario sc = sim::default_scenario(static_cast<std::uint64_t>(seed));
        for (auto [chart, total] : {std::pair{"fixed", &fixed}, std::pair{"paper", &paper}}) {
            sim::MissionOptions opt;
            opt.chart = chart;
            opt.duration_s = sc.duration_s;
            double sim_s = 0;
            total->wall_s += fastest(repeats, [&] { sim_s = sim::run_mission(sc.arena, sc.params, sc.robot, opt).sim_s; });
            total->sim_s += sim_s;
        }
        const std::vector<MotorCommand> commands = record_commands(sc);
        bare.wall_s += fastest(repeats, [&] {
            sim::World world(sc.arena, sc.robot, sc.params.seed);
            for (const MotorCommand& cmd : commands) world.step(1.0 / 60, cmd);
        });
        bare.sim_s += static_cast<double>(commands.size()) / 60;
    }
    const auto line = [](const char* what, const Total& t) {
        std::printf("%-22s %7.0f s simulated in %6.3f s wall: %6.0fx real time\n", what, t.sim_s, t.wall_s, t.sim_s / t.wall_s);
    };
    std::printf("%d missions, fastest of %d runs each\n", missions, repeats);
    line("mission fixed", fixed);
    line("mission paper", paper);
    line("bare Box2D (ceiling)", bare);
    std::printf("fixed runs at %.0f%% of the ceiling (same motions)\n",
                100.0 * (fixed.sim_s / fixed.wall_s) / (bare.sim_s / bare.wall_s));
    return 0;
}
