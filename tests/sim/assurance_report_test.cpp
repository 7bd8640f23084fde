// forager report's run-time monitor table (docs/assurance.md) against a
// recount from the missions' traces: 200 missions of each chart, each trace
// replayed through the chart and a fresh spec::Monitors; the first violation
// of each monitor must be the mission line's ("broken"), every tick's
// monitors column what the replay fires, and the report's counts (held
// throughout, complete) the recount's.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/sweep.hpp"
#include "sim/sweep_report.hpp"
#include "sim/trace_recording.hpp"
#include "spec/monitors.hpp"
#include "statecharts/charts.hpp"

using namespace forager;
namespace fs = std::filesystem;

namespace {

constexpr int kMissions = 200;
constexpr double kDuration = 300; // one work cycle and the way home to rest: every kind of state

struct First {
    std::string monitor;
    double t;
};

// The trace replayed: each monitor's first violation, in order. Fails the
// test where a tick's monitors column is not what the replay fires.
std::vector<First> recount(const std::string& csv, const std::string& chart_name) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    auto chart = make_chart(chart_name);
    const Params params;
    spec::Monitors m(chart->graph(), params, spec::bounds_of(params, 0.02));
    std::vector<First> firsts;
    std::set<std::size_t> seen;
    std::vector<spec::Violation> out;
    while (std::getline(in, line)) {
        std::vector<std::string> c;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
        if (line.back() == ',') c.emplace_back();
        const double t = std::stod(c[0]);
        const Predicates v = sim::predicates_from_string(c[9]);
        const int row = chart->step(v);
        EXPECT_EQ(chart->active_path(), c[10]) << csv << " at " << t;
        out.clear();
        m.observe(t, v, row, chart->active().leaf(), out);
        std::string names;
        for (const auto& x : out) {
            names += (names.empty() ? "" : " ") + m.list()[x.monitor].name;
            if (seen.insert(x.monitor).second) firsts.push_back({m.list()[x.monitor].name, x.t});
        }
        EXPECT_EQ(c[14], names) << csv << " at " << t;
    }
    return firsts;
}

bool complete(const nlohmann::json& j) {
    if (j["delivered"] != j["objects"]) return false;
    for (const auto& f : j["failures"])
        for (const char* k : {"escaped", "stuck", "battery-stop"})
            if (f["kind"] == k) return false;
    return true;
}

} // namespace

TEST(AssuranceReport, TableMatchesARecountFromTheTraces) {
    const fs::path dir = fs::temp_directory_path() / ("forager-assurance-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const std::string chart : {"fixed", "paper"}) {
        SCOPED_TRACE(chart);
        sim::SweepOptions opt;
        opt.chart = chart;
        opt.duration_s = kDuration;
        opt.trace_dir = dir.string();
        const std::string lines = (dir / (chart + ".jsonl")).string();
        std::ofstream file(lines);
        std::map<std::string, int> broken, broken_complete; // the recount
        int all_held = 0, all_held_complete = 0, with_any = 0;
        for (std::uint64_t seed = 1; seed <= kMissions; ++seed) {
            const nlohmann::json j = sim::sweep_record(opt, seed);
            file << j.dump() << "\n";
            const std::string csv = (dir / (std::to_string(seed) + ".csv")).string();
            const std::vector<First> firsts = recount(csv, chart);
            fs::remove(csv);
            ASSERT_EQ(firsts.size(), j["broken"].size()) << "seed " << seed;
            bool held = true;
            for (std::size_t i = 0; i < firsts.size(); ++i) {
                EXPECT_EQ(firsts[i].monitor, j["broken"][i]["monitor"]) << "seed " << seed;
                EXPECT_NEAR(firsts[i].t, j["broken"][i]["t"].get<double>(), 0.0005) << "seed " << seed; // the trace's %.3f
                ++broken[firsts[i].monitor];
                broken_complete[firsts[i].monitor] += complete(j);
                held = held && spec::find_assumption(firsts[i].monitor) == nullptr;
            }
            all_held += held;
            all_held_complete += held && complete(j);
            with_any += !firsts.empty();
        }
        file.close();
        const auto groups = sim::read_sweeps({lines});
        ASSERT_EQ(groups.size(), 1u);
        const sim::SweepGroup& g = groups[0];
        EXPECT_EQ(g.monitored, kMissions);
        EXPECT_EQ(g.all_held, all_held);
        EXPECT_EQ(g.all_held_complete, all_held_complete);
        EXPECT_EQ(g.monitors.size(), broken.size());
        for (const auto& [name, n] : broken) {
            ASSERT_EQ(g.monitors.count(name), 1u) << name;
            EXPECT_EQ(g.monitors.at(name).broken, n) << name;
            EXPECT_EQ(g.monitors.at(name).broken_complete, broken_complete[name]) << name;
        }
        // The report prints a row per assumption with its held count.
        const std::string md = sim::format_assurance_markdown(groups);
        for (const auto& a : spec::assumptions()) {
            if (!a.broken && std::string(a.name) == "sensors-free") continue;
            const int held = kMissions - (broken.count(a.name) ? broken[a.name] : 0);
            char pct[16];
            std::snprintf(pct, sizeof pct, "%.1f%%", 100.0 * held / kMissions);
            EXPECT_NE(md.find("| " + chart + " | 200 | " + a.name + " | " + pct), std::string::npos) << a.name << "\n" << md;
        }
        std::printf("%s: %d of %d missions fired a monitor; %d held every assumption\n", chart.c_str(), with_any, kMissions, all_held);
    }
    fs::remove_all(dir);
}
