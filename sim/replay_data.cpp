#include "sim/replay_data.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "sim/svg.hpp"

namespace forager::sim {
namespace {

using Series = std::vector<std::int64_t>;

Series deltas(const Series& v) {
    Series d(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) d[i] = i == 0 ? v[0] : v[i] - v[i - 1];
    return d;
}

Series runs(const Series& v) {
    Series r;
    for (std::size_t i = 0; i < v.size();) {
        std::size_t j = i;
        while (j < v.size() && v[j] == v[i]) ++j;
        r.push_back(v[i]);
        r.push_back(static_cast<std::int64_t>(j - i));
        i = j;
    }
    return r;
}

std::int64_t quant(double v, int q) { return static_cast<std::int64_t>(std::llround(v * q)); }

// One frame field over every frame, quantized by q.
nlohmann::json field(const Recording& rec, int q, const std::function<double(const Frame&)>& get) {
    Series v;
    v.reserve(rec.frames.size());
    for (const Frame& f : rec.frames) v.push_back(quant(get(f), q));
    return pack(v, q);
}

// The chart's leaf index of every recorded state path.
std::vector<int> leaves_of(const Recording& rec, const ChartGraph& chart) {
    std::vector<int> leaf;
    for (const std::string& path : rec.states) {
        const int s = chart.find_state(path);
        if (s < 0) throw std::runtime_error("state '" + path + "' is not in chart '" + chart.name + "'");
        leaf.push_back(s);
    }
    return leaf;
}

nlohmann::json frames_of(const Recording& rec, const ChartGraph& chart) {
    const std::vector<int> leaf = leaves_of(rec, chart);
    const int tq = rec.has_readings ? 1000 : 1; // milliseconds; a counterexample's steps
    nlohmann::json f = {
        {"t", field(rec, tq, [](const Frame& fr) { return fr.t; })},
        {"s", field(rec, 1, [&](const Frame& fr) { return leaf[static_cast<std::size_t>(fr.state)]; })},
        {"row", field(rec, 1, [](const Frame& fr) { return fr.row; })},
        {"fired", field(rec, 1, [](const Frame& fr) { return fr.fired ? 1 : 0; })},
        {"pr", field(rec, 1, [](const Frame& fr) { return fr.predicates.bits; })}};
    if (!rec.frames.empty() && rec.frames.front().has_pose) {
        f["x"] = field(rec, 100, [](const Frame& fr) { return fr.x; }); // millimetres
        f["y"] = field(rec, 100, [](const Frame& fr) { return fr.y; });
        f["h"] = field(rec, 100, [](const Frame& fr) { return fr.heading; });
        f["held"] = field(rec, 1, [](const Frame& fr) { return fr.held; });
    }
    if (rec.has_readings) {
        f["fl"] = field(rec, 10, [](const Frame& fr) { return fr.floor_light; });
        f["gl"] = field(rec, 10, [](const Frame& fr) { return fr.gripper_light; });
        f["us"] = field(rec, 10, [](const Frame& fr) { return fr.ultrasonic_cm; });
        f["mv"] = field(rec, 1, [](const Frame& fr) { return fr.battery_mv; });
        f["tc"] = field(rec, 1, [](const Frame& fr) { return fr.touch ? 1 : 0; });
        f["l"] = field(rec, 1, [](const Frame& fr) { return fr.left; });
        f["r"] = field(rec, 1, [](const Frame& fr) { return fr.right; });
        f["g"] = field(rec, 1, [](const Frame& fr) { return fr.gripper; });
    }
    return f;
}

// Each object's positions (mm) at the frames where it moved, from frame 0.
nlohmann::json objects_of(const Recording& rec) {
    nlohmann::json out = nlohmann::json::array();
    const std::size_t n = rec.arena.objects.size();
    if (n == 0 || rec.objects.size() < rec.frames.size() * n * 2) return out;
    for (std::size_t o = 0; o < n; ++o) {
        Series fs, xs, ys;
        for (std::size_t i = 0; i < rec.frames.size(); ++i) {
            const std::int64_t x = quant(rec.objects[(i * n + o) * 2], 100), y = quant(rec.objects[(i * n + o) * 2 + 1], 100);
            if (!xs.empty() && x == xs.back() && y == ys.back()) continue;
            fs.push_back(static_cast<std::int64_t>(i));
            xs.push_back(x);
            ys.push_back(y);
        }
        out.push_back({{"f", pack(fs, 1)}, {"x", pack(xs, 100)}, {"y", pack(ys, 100)}});
    }
    return out;
}

// The recording's events and every rest begun (a leaf whose phase is Rest
// entered), by time: [t, kind, x, y]. A trace has no world to say when an
// object was gripped: there grasp and release are the chart's (a Grasp leaf,
// a delivering leaf, entered).
nlohmann::json events_of(const Recording& rec, const ChartGraph& chart) {
    std::vector<Event> events = rec.events;
    const std::vector<int> leaf = leaves_of(rec, chart);
    const bool world = std::any_of(events.begin(), events.end(), [](const Event& e) { return e.kind == "grasp" || e.kind == "release"; });
    const auto kind = [&](const Frame& f) -> const char* {
        const StateInfo& s = chart.states[static_cast<std::size_t>(leaf[static_cast<std::size_t>(f.state)])];
        if (s.phase == Phase::Rest) return "rest";
        if (!world && s.phase == Phase::Grasp) return "grasp";
        if (!world && s.delivers) return "release";
        return nullptr;
    };
    for (std::size_t i = 0; i < rec.frames.size(); ++i)
        if (const char* k = kind(rec.frames[i]); k && (i == 0 || kind(rec.frames[i - 1]) != k))
            events.push_back({rec.frames[i].t, rec.frames[i].x, rec.frames[i].y, k});
    std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
    nlohmann::json out = nlohmann::json::array();
    for (const Event& e : events)
        out.push_back({static_cast<double>(quant(e.t, 1000)) / 1000, e.kind, static_cast<double>(quant(e.x, 100)) / 100,
                       static_cast<double>(quant(e.y, 100)) / 100});
    return out;
}

nlohmann::json chart_of(const ChartGraph& chart) {
    nlohmann::json states = nlohmann::json::array(), rows = nlohmann::json::array(), named = nlohmann::json::object();
    for (const StateInfo& s : chart.states)
        states.push_back({s.path, s.parent, s.composite ? 1 : 0, state_colour(top_state(s.path))});
    for (const RowInfo& r : chart.rows) rows.push_back({r.source, r.target, r.negotiator, r.guard, r.guard_expanded});
    for (const NamedInfo& n : chart.named) named[n.name] = {n.expr, n.sentence};
    return {{"name", chart.name}, {"states", states}, {"rows", rows}, {"named", named}};
}

nlohmann::json arena_of(const Arena& a) {
    nlohmann::json obstacles = nlohmann::json::array();
    for (const Box& b : a.obstacles) obstacles.push_back({b.center.x, b.center.y, b.half_w, b.half_h});
    return {{"w", a.width},          {"h", a.height},         {"line", a.line_width},
            {"r", a.corner_radius},  {"outside", a.outside_light},
            {"hive", {a.hive.center.x, a.hive.center.y, a.hive.half_w, a.hive.half_h}},
            {"home", a.home_radius}, {"obstacles", obstacles}, {"objr", a.object_radius}};
}

} // namespace

nlohmann::json pack(const std::vector<std::int64_t>& series, int q) {
    const Series d = deltas(series);
    const nlohmann::json candidates[] = {{{"k", "d"}, {"q", q}, {"v", d}},
                                         {{"k", "r"}, {"q", q}, {"v", runs(series)}},
                                         {{"k", "dr"}, {"q", q}, {"v", runs(d)}}};
    std::size_t best = 0, best_size = candidates[0].dump().size();
    for (std::size_t i = 1; i < 3; ++i)
        if (const std::size_t size = candidates[i].dump().size(); size < best_size) {
            best = i;
            best_size = size;
        }
    return candidates[best];
}

nlohmann::json replay_data(const Recording& rec, const ChartGraph& chart, const Params& params) {
    nlohmann::json d;
    d["title"] = rec.title;
    d["unit"] = rec.has_readings ? "s" : "step";
    d["arena"] = rec.has_arena ? arena_of(rec.arena) : nlohmann::json();
    d["chart"] = chart_of(chart);
    nlohmann::json preds = nlohmann::json::array();
    for (Pred p : kAllPreds) preds.push_back(pred_name(p));
    d["preds"] = preds;
    d["params"] = {{"fl", params.edge_light_below},
                   {"gl", params.object_light_above},
                   {"us", {params.hive_cm_below, params.near_hive_cm_below}},
                   {"mv", params.battery_low_mv}};
    d["cycle"] = rec.cycle_start;
    d["f"] = frames_of(rec, chart);
    d["objects"] = rec.has_arena ? objects_of(rec) : nlohmann::json::array();
    d["events"] = events_of(rec, chart);
    return d;
}

} // namespace forager::sim
