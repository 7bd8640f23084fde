// sim_bench: how much faster than real time a mission runs, beside the same
// world stepped by Box2D alone (no controller, no sensors): the ceiling.
// One core, headless. Usage: build/release/sim_bench [missions=20]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "sim/mission.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"
#include "core/controller.hpp"
#include "statecharts/chart.hpp"
#include <vector>

using namespace forager;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
    const int missions = argc > 1 ? std::atoi(argv[1]) : 20;
    if (missions <= 0) {
        std::fprintf(stderr, "sim_bench: missions must be a positive number\n");
        return 2;
    }
    for (const char* chart : {"fixed", "paper"}) {
        double sim_s = 0, wall_s = 0;
        for (int seed = 1; seed <= missions; ++seed) {
            const sim::Scenario sc = sim::default_scenario(static_cast<std::uint64_t>(seed));
            sim::MissionOptions opt;
            opt.chart = chart;
            opt.duration_s = sc.duration_s;
            const auto t0 = Clock::now();
            const sim::MissionResult r = sim::run_mission(sc.arena, sc.params, sc.robot, opt);
            wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
            sim_s += r.sim_s;
        }
        std::printf("mission  %-5s  %3d missions, %7.0f s simulated in %6.3f s wall: %6.0fx real time\n", chart, missions,
                    sim_s, wall_s, sim_s / wall_s);
    }
    // The ceiling: each fixed mission's world stepped again by Box2D alone,
    // under the motor commands the controller chose (recorded at 50 Hz), so
    // the same bodies collide the same way with nothing sensed or decided.
    double sim_s = 0, wall_s = 0;
    for (int seed = 1; seed <= missions; ++seed) {
        const sim::Scenario sc = sim::default_scenario(static_cast<std::uint64_t>(seed));
        std::vector<MotorCommand> commands; // one per physics step
        {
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
        }
        sim::World world(sc.arena, sc.robot, sc.params.seed);
        const auto t0 = Clock::now();
        for (const MotorCommand& cmd : commands) world.step(1.0 / 60, cmd);
        wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
        sim_s += static_cast<double>(commands.size()) / 60;
    }
    std::printf("bare Box2D    %3d worlds,   %7.0f s simulated in %6.3f s wall: %6.0fx real time (ceiling, fixed's motions)\n",
                missions, sim_s, wall_s, sim_s / wall_s);
    return 0;
}
