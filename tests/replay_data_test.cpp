// The replay page's data: pack() is undone by the page's unpack (the same
// three packings re-implemented here), picks the shortest, and a trace replayed
// through the chart fires the rows the mission recorded.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/mission.hpp"
#include "sim/replay_data.hpp"
#include "sim/scenario.hpp"
#include "sim/trace_recording.hpp"
#include "statecharts/charts.hpp"

using namespace forager;
using namespace forager::sim;

namespace {
// sim/replay_page.js's unpack, on integers (before the division by q).
std::vector<std::int64_t> unpacked(const nlohmann::json& p) {
    std::vector<std::int64_t> v = p.at("v").get<std::vector<std::int64_t>>(), out;
    const std::string k = p.at("k");
    if (k == "r" || k == "dr") {
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.insert(out.end(), static_cast<std::size_t>(v[i + 1]), v[i]);
        v = out;
    }
    if (k == "d" || k == "dr")
        for (std::size_t i = 1; i < v.size(); ++i) v[i] += v[i - 1];
    return v;
}
} // namespace

TEST(ReplayData, PackIsUndoneAndPicksTheShortest) {
    const std::vector<std::int64_t> steady(500, 7), ramp = [] { std::vector<std::int64_t> v; for (int i = 0; i < 500; ++i) v.push_back(100 * i); return v; }(),
                                    noisy = {5, -3, 12, 9, 9, 40, -41, 0, 3};
    EXPECT_EQ(pack(steady, 1).at("k"), "r");
    EXPECT_EQ(pack(ramp, 1).at("k"), "dr");
    for (const auto* s : {&steady, &ramp, &noisy}) {
        const nlohmann::json p = pack(*s, 10);
        EXPECT_EQ(p.at("q"), 10);
        EXPECT_EQ(unpacked(p), *s) << p.dump();
    }
    EXPECT_TRUE(unpacked(pack({}, 1)).empty());
}

TEST(ReplayData, PredicatesReadBackAsWritten) {
    Predicates p;
    p.set(Pred::obj).set(Pred::near_hive).set(Pred::reverse_done);
    EXPECT_EQ(predicates_from_string(to_string(p)), p);
    EXPECT_EQ(predicates_from_string("-"), Predicates{});
    EXPECT_THROW(predicates_from_string("obj nonsense"), std::runtime_error);
}

// The rows recomputed from a trace's predicates are the rows the mission's
// controller fired, frame by frame.
TEST(ReplayData, ATraceReplaysTheRowsTheMissionFired) {
    const std::string csv = ::testing::TempDir() + "replay_rows.csv";
    const Scenario sc = default_scenario(3);
    MissionOptions opt;
    opt.duration_s = 200;
    opt.record_every_s = 0.02; // every control tick
    opt.trace_csv = csv;
    const MissionResult r = run_mission(sc.arena, sc.params, sc.robot, opt);
    const auto chart = make_chart("fixed", sc.params.exit_home);
    const Recording rec = recording_from_trace(csv, *chart);
    ASSERT_EQ(rec.frames.size(), r.recording.frames.size());
    int fired = 0;
    for (std::size_t i = 0; i < rec.frames.size(); ++i) {
        ASSERT_EQ(rec.frames[i].row, r.recording.frames[i].row) << "tick " << i;
        ASSERT_EQ(rec.frames[i].fired, r.recording.frames[i].fired) << "tick " << i;
        fired += rec.frames[i].fired ? 1 : 0;
    }
    EXPECT_GT(fired, 20);
    const auto paper = make_chart("paper", sc.params.exit_home);
    EXPECT_THROW(recording_from_trace(csv, *paper), std::runtime_error);
    std::remove(csv.c_str());
}
