#include "sim/mission.hpp"

#include <chrono>
#include <memory>
#include <vector>

#include "core/controller.hpp"
#include "sim/monitors/battery_home.hpp"
#include "sim/monitors/battery_stop.hpp"
#include "sim/monitors/delivers.hpp"
#include "sim/monitors/escaped.hpp"
#include "sim/monitors/no_loss.hpp"
#include "sim/monitors/recollected.hpp"
#include "sim/monitors/released_at_home.hpp"
#include "sim/monitors/stuck.hpp"
#include "sim/parts/deliveries.hpp"
#include "sim/parts/faults.hpp"
#include "sim/parts/odometry.hpp"
#include "sim/parts/assurance.hpp"
#include "sim/parts/predicate_log.hpp"
#include "sim/parts/recorder.hpp"
#include "sim/parts/row_coverage.hpp"
#include "sim/parts/trace_writer.hpp"
#include "sim/parts/work_cycles.hpp"
#include "sim/world.hpp"
#include "statecharts/charts.hpp"

namespace forager::sim {

const std::vector<std::string>& property_names() {
    static const std::vector<std::string> names = {"inside", "no-loss", "no-stuck", "delivers", "released-at-home", "battery-home"};
    return names;
}

const std::vector<FailureKind>& failure_kinds() {
    static const std::vector<FailureKind> kinds = {
        {"escaped", "inside"},         {"lost", "no-loss"},       {"stuck", "no-stuck"},
        {"undelivered", "delivers"},   {"released-away", "released-at-home"}, {"battery-away", "battery-home"},
        {"re-collected", nullptr},     {"battery-stop", nullptr},
    };
    return kinds;
}

bool MissionResult::has(const std::string& kind) const {
    for (const auto& f : failures)
        if (f.kind == kind) return true;
    return false;
}

const Margin* MissionResult::margin(const std::string& property) const {
    for (const auto& m : margins)
        if (m.property == property) return &m;
    return nullptr;
}

namespace {
using Parts = std::vector<std::unique_ptr<MissionPart>>;

// The loop's parts, in the order their hooks run: the order decides the order
// of failures reported on one tick, so it is part of the trace's byte identity.
// The monitors that keep margins but report no failure of the paper's kinds
// come last, so those kinds keep their order.
Parts make_parts(const Arena& arena, const RobotSpec& robot, const MissionOptions& opt, const World& world,
                 const Controller& controller, MissionResult& res) {
    const std::size_t rows = controller.chart().graph().rows.size();
    Parts parts;
    parts.push_back(std::make_unique<Odometry>(arena.robot_start, opt.control_dt));
    parts.push_back(std::make_unique<Recorder>(arena, opt.record_every_s, res));
    auto assurance = std::make_unique<Assurance>(controller, opt.control_dt);
    const Assurance& monitors = *assurance;
    parts.push_back(std::move(assurance)); // before the trace, which writes what it saw this tick
    parts.push_back(std::make_unique<TraceWriter>(opt.trace_csv, monitors));
    parts.push_back(std::make_unique<WorkCycles>());
    parts.push_back(std::make_unique<RowCoverage>(rows, res));
    parts.push_back(std::make_unique<PredicateLog>(opt.keep_predicates));
    auto deliveries = std::make_unique<Deliveries>(arena, world, res);
    const Deliveries& home = *deliveries;
    parts.push_back(std::make_unique<BatteryStopMonitor>());
    parts.push_back(std::make_unique<StuckMonitor>(arena, opt, home));
    auto recollected = std::make_unique<RecollectedMonitor>(home);
    parts.push_back(std::move(deliveries));
    parts.push_back(std::move(recollected));
    parts.push_back(std::make_unique<EscapedMonitor>(opt.escape_grace_s, arena, robot));
    parts.push_back(std::make_unique<NoLossMonitor>(arena, home));
    parts.push_back(std::make_unique<ReleasedAtHomeMonitor>(arena));
    parts.push_back(std::make_unique<DeliversMonitor>(home, opt.duration_s));
    parts.push_back(std::make_unique<BatteryHomeMonitor>(arena, home, opt.duration_s));
    return parts;
}
} // namespace

MissionResult run_mission(const Arena& arena, const Params& params, const RobotSpec& robot, const MissionOptions& opt) {
    const auto wall0 = std::chrono::steady_clock::now();
    Controller controller(make_chart(opt.chart, params.exit_home), params);
    World world(arena, faulty_robot(robot, opt.faults), params.seed);
    FaultInjector faults(opt.faults, params.seed);
    MissionResult res;
    res.chart = opt.chart;
    res.seed = params.seed;
    for (const auto& name : property_names()) res.margins.push_back({name, 1, 0, 0, 0, 0, ""});
    const Parts parts = make_parts(arena, robot, opt, world, controller, res);

    // Control ticks and physics steps interleave on one clock until time is
    // up, the robot has left the area or every object is home.
    MotorCommand cmd;
    double next_control = 0;
    double t = 0;
    bool over = false;
    while (t < opt.duration_s && !over) {
        if (t + 1e-9 >= next_control) {
            const Readings r = faults.sense(world.sense(), t);
            cmd = controller.tick(r, t);
            next_control += opt.control_dt;
            const Tick tick{t, r, controller, cmd, world.pose(), world};
            for (const auto& part : parts) part->on_tick(tick, res);
        }
        world.step(opt.physics_dt, faults.command(cmd));
        t += opt.physics_dt;
        const Step step{t, world.pose(), world};
        for (const auto& part : parts) over = part->on_step(step, res) || over;
    }
    for (const auto& part : parts) part->on_end(res);
    finish_recording(res, opt.record_every_s);
    res.sim_s = t;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

} // namespace forager::sim
