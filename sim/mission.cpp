#include "sim/mission.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <set>
#include <stdexcept>

#include "core/controller.hpp"
#include "core/trace_csv.hpp"
#include "sim/world.hpp"
#include "statecharts/chart.hpp"

namespace forager::sim {

std::string faults_label(const Faults& f) {
    std::string s;
    char b[96];
    const auto add = [&](const char* text) { s += (s.empty() ? "" : " ") + std::string(text); };
    if (f.noise_scale != 1) { std::snprintf(b, sizeof b, "noise=%g", f.noise_scale); add(b); }
    if (f.drop_rate > 0) { std::snprintf(b, sizeof b, "drop=%g", f.drop_rate); add(b); }
    if (f.touch_stuck_from_s >= 0) { std::snprintf(b, sizeof b, "touch-stuck=%g-%g", f.touch_stuck_from_s, f.touch_stuck_to_s); add(b); }
    if (f.motor_imbalance != 0) { std::snprintf(b, sizeof b, "imbalance=%g", f.motor_imbalance); add(b); }
    if (f.battery_start_mv > 0) { std::snprintf(b, sizeof b, "battery=%g", f.battery_start_mv); add(b); }
    return s;
}

bool MissionResult::has(const std::string& kind) const {
    for (const auto& f : failures)
        if (f.kind == kind) return true;
    return false;
}

namespace {
std::string top_of(const std::string& path) { return path.substr(0, path.find('/')); }
double dist(Vec a, Vec b) { return std::hypot(a.x - b.x, a.y - b.y); }
} // namespace

Confinement confinement(const std::deque<std::pair<double, Vec>>& recent, const Arena& arena, double radius) {
    if (recent.empty()) return Confinement::None;
    bool in_place = true, at_home = true;
    for (const auto& q : recent) {
        in_place = in_place && dist(q.second, recent.front().second) < radius;
        at_home = at_home && dist(q.second, arena.hive.center) < arena.home_radius;
    }
    return in_place ? Confinement::InPlace : at_home ? Confinement::AtHome : Confinement::None;
}

std::optional<double> TurnBacks::tick(Phase phase, int held, Vec at, double t, double radius, double away) {
    const bool turned_back = phase == Phase::Backoff && before != Phase::Backoff;
    before = phase;
    if (held != object) {
        object = held;
        places.clear();
    }
    if (held < 0) return std::nullopt;
    for (Place& p : places) p.left = p.left || dist(p.at, at) > away;
    if (!turned_back) return std::nullopt;
    const auto again = std::find_if(places.begin(), places.end(), [&](const Place& p) { return p.left && dist(p.at, at) < radius; });
    const std::optional<double> since = again == places.end() ? std::nullopt : std::optional<double>(again->t);
    places.push_back({at, t});
    return since;
}

MissionResult run_mission(const Arena& arena, const Params& params, const RobotSpec& robot, const MissionOptions& opt) {
    const auto wall0 = std::chrono::steady_clock::now();
    Controller controller(make_chart(opt.chart, params.exit_home), params);
    RobotSpec spec = robot;
    spec.light_noise *= opt.faults.noise_scale;
    spec.us_noise_cm *= opt.faults.noise_scale;
    if (opt.faults.battery_start_mv > 0) spec.battery_start_mv = opt.faults.battery_start_mv;
    World world(arena, spec, params.seed);
    Rng fault_rng = Rng::seeded(params.seed, 300); // its own stream: faults off leaves every other draw as it was
    Readings previous;
    bool have_previous = false;
    MissionResult res;
    res.chart = opt.chart;
    res.seed = params.seed;
    // Objects that start at home are there already: the mission is to bring the others.
    std::set<int> home;
    for (std::size_t i = 0; i < world.object_count(); ++i)
        if (dist(world.object(i), arena.hive.center) < arena.home_radius) home.insert(static_cast<int>(i));
    res.objects = static_cast<int>(world.object_count() - home.size());
    const std::size_t at_home_before = home.size();

    std::ofstream trace;
    // The trace is written beside its name and renamed at the end; if the run
    // throws (a bad reading), the partial file goes.
    struct Partial {
        std::string path;
        bool done = false;
        ~Partial() {
            if (!done && !path.empty()) std::remove(path.c_str());
        }
    } partial{opt.trace_csv.empty() ? "" : opt.trace_csv + ".tmp"};
    if (!opt.trace_csv.empty()) {
        trace.open(opt.trace_csv + ".tmp", std::ios::trunc);
        if (!trace) throw std::runtime_error("cannot write trace '" + opt.trace_csv + "'");
        trace << trace_csv_header();
    }

    double last_delivery = 0;
    int held_before = -1;
    bool resting_before = false;
    std::deque<std::pair<double, Vec>> recent; // (t, position) while not resting, once a second
    TurnBacks turn_backs;
    double next_sample = 0;
    MotorCommand cmd;
    double next_control = 0;
    double outside_since = -1; // when the robot was last seen leaving the area
    double next_record = 0;
    if (opt.record_every_s > 0) res.recording.arena = arena;
    double t = 0;
    Vec last{arena.robot_start};
    while (t < opt.duration_s) {
        if (t + 1e-9 >= next_control) {
            Readings r = world.sense();
            if (opt.faults.drop_rate > 0) {
                const bool dropped = fault_rng.unit() < opt.faults.drop_rate; // one draw every tick
                if (have_previous && dropped) r = previous;
                previous = r;
                have_previous = true;
            }
            if (opt.faults.touch_stuck_from_s >= 0 && t >= opt.faults.touch_stuck_from_s && t <= opt.faults.touch_stuck_to_s)
                r.touch = true;
            cmd = controller.tick(r, t);
            next_control += opt.control_dt;
            const std::string& path = controller.state_path();
            res.time_in[top_of(path)] += opt.control_dt;
            const Pose p = world.pose();
            if (opt.record_every_s > 0 && t + 1e-9 >= next_record) {
                next_record += opt.record_every_s;
                Frame f;
                f.t = t;
                f.x = p.x;
                f.y = p.y;
                f.heading = p.heading;
                f.state = res.recording.state_index(path);
                f.held = world.held_object();
                f.floor_light = r.floor_light;
                f.gripper_light = r.gripper_light;
                f.ultrasonic_cm = r.ultrasonic_cm;
                f.battery_mv = r.battery_mv;
                f.touch = r.touch;
                f.predicates = to_string(controller.predicates());
                f.left = cmd.left;
                f.right = cmd.right;
                f.gripper = cmd.gripper;
                res.recording.frames.push_back(f);
                for (std::size_t i = 0; i < world.object_count(); ++i) {
                    res.recording.objects.push_back(world.object(i).x);
                    res.recording.objects.push_back(world.object(i).y);
                }
            }
            if (trace.is_open())
                write_trace_row(trace, {t, TracePose{p.x, p.y, p.heading}, r, controller.predicates(), path, cmd});
            const bool resting = controller.clocks().phase == Phase::Rest || controller.clocks().phase == Phase::Stopped;
            if (resting && !resting_before && controller.clocks().phase == Phase::Rest) ++res.rests;
            if (!resting && resting_before && controller.clocks().phase != Phase::Stopped) ++res.work_cycles;
            resting_before = resting;
            if (path.find("Stopped") != std::string::npos && !res.has("battery-stop"))
                res.failures.push_back({"battery-stop", t, p.x, p.y, ""});
            const auto loop = turn_backs.tick(controller.clocks().phase, world.held_object(), {p.x, p.y}, t, opt.turn_back_radius, opt.stuck_radius);
            if (loop && !res.has("stuck")) {
                char why[96];
                std::snprintf(why, sizeof why, "turned back again where this return was turned back at %.1f s", *loop);
                res.failures.push_back({"stuck", t, p.x, p.y, why});
            }
            // Stuck: confined to a small region, without a delivery, while not resting.
            // Positions are sampled once a second: the check stays off the per-tick path.
            if (!resting && t >= next_sample && !res.has("stuck")) {
                next_sample = t + 1.0;
                recent.push_back({t, {p.x, p.y}});
                while (recent.front().first < t - opt.stuck_window_s) recent.pop_front();
                const bool long_enough = t - last_delivery >= opt.stuck_window_s && recent.front().first <= t - opt.stuck_window_s + 1;
                const Confinement shape = long_enough ? confinement(recent, arena, opt.stuck_radius) : Confinement::None;
                if (shape != Confinement::None) {
                    char why[96];
                    if (shape == Confinement::InPlace)
                        std::snprintf(why, sizeof why, "within %.0f cm of one place since %.1f s", opt.stuck_radius * 10, recent.front().first);
                    else
                        std::snprintf(why, sizeof why, "never out of the home area since %.1f s", recent.front().first);
                    res.failures.push_back({"stuck", t, p.x, p.y, why});
                }
            }
        }
        MotorCommand applied = cmd;
        if (opt.faults.motor_imbalance != 0)
            applied.right = static_cast<int>(std::lround(cmd.right * (1.0 - opt.faults.motor_imbalance)));
        world.step(opt.physics_dt, applied);
        t += opt.physics_dt;
        const Pose p = world.pose();
        res.distance_dm += dist({p.x, p.y}, last);
        last = {p.x, p.y};

        const int held = world.held_object();
        if (held >= 0 && held_before < 0) {
            res.recording.events.push_back({t, p.x, p.y, "grasp"});
            if (home.count(held)) res.failures.push_back({"re-collected", t, p.x, p.y, ""});
        }
        if (held < 0 && held_before >= 0) res.recording.events.push_back({t, p.x, p.y, "release"});
        if (held < 0 && held_before >= 0) {
            if (dist(world.object(static_cast<std::size_t>(held_before)), arena.hive.center) < arena.home_radius) {
                if (home.insert(held_before).second) {
                    res.collection_s.push_back(t - last_delivery);
                    last_delivery = t;
                }
            } else {
                home.erase(held_before);
            }
        }
        held_before = held;
        if (!world.escaped()) {
            outside_since = -1;
        } else if (outside_since < 0) {
            outside_since = t;
        } else if (t - outside_since >= opt.escape_grace_s) {
            res.failures.push_back({"escaped", outside_since, p.x, p.y, ""});
            break;
        }
        if (home.size() == world.object_count()) break; // mission complete
    }
    res.delivered = static_cast<int>(home.size()) - static_cast<int>(at_home_before);
    for (const auto& f : res.failures) res.recording.events.push_back({f.t, f.x, f.y, f.kind});
    if (opt.record_every_s <= 0) res.recording = Recording{};
    res.sim_s = t;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (trace.is_open()) {
        trace.close();
        if (!trace || std::rename((opt.trace_csv + ".tmp").c_str(), opt.trace_csv.c_str()) != 0)
            throw std::runtime_error("cannot write trace '" + opt.trace_csv + "'");
        partial.done = true;
    }
    return res;
}

} // namespace forager::sim
