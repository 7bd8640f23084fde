// Sweeps and their report: resuming, shards, and the statistics by hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/scenario.hpp"
#include "sim/space.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_merge.hpp"
#include "sim/sweep_report.hpp"
#include "statecharts/charts.hpp"

using namespace forager::sim;

namespace {
std::string temp_path(const std::string& name) { return "/tmp/forager-sweep-" + std::to_string(getpid()) + "-" + name; }
std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST(SweepStats, MeanMedianP90AndConfidenceByHand) {
    const Stats s = stats_of({4, 1, 3, 2, 10});
    EXPECT_DOUBLE_EQ(s.mean, 4.0);
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_NEAR(s.p90, 7.6, 1e-9); // between 4 and 10 at 0.9 * 4 = 3.6
    // sd = sqrt((0 + 9 + 1 + 4 + 36) / 4) = sqrt(12.5); 1.96 * sd / sqrt(5)
    EXPECT_NEAR(s.ci95, 1.96 * std::sqrt(12.5) / std::sqrt(5.0), 1e-9);
    const auto [lo, hi] = wilson95(5, 10);
    EXPECT_NEAR(lo, 0.2366, 1e-4);
    EXPECT_NEAR(hi, 0.7634, 1e-4);
}

TEST(Sweep, ResumesAndCutsAnInterruptedLastLine) {
    const std::string out = temp_path("a.jsonl");
    std::remove(out.c_str());
    SweepOptions o;
    o.first_seed = 1;
    o.last_seed = 3;
    o.duration_s = 20;
    o.jobs = 2;
    o.out = out;
    const std::atomic<bool> stop{false};
    EXPECT_EQ(run_sweep(o, stop, nullptr), 3u);
    EXPECT_EQ(run_sweep(o, stop, nullptr), 0u) << "every seed is in the file";
    { // a write cut short by a kill
        std::ofstream app(out, std::ios::app);
        app << "{\"chart\":\"fixed\",\"seed\":4,\"deliv";
    }
    o.last_seed = 4;
    EXPECT_EQ(seeds_done(out, "fixed", "").size(), 3u);
    EXPECT_EQ(run_sweep(o, stop, nullptr), 1u);
    const auto groups = read_sweeps({out});
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].missions, 4);
    EXPECT_EQ(groups[0].objects, 36);
    std::remove(out.c_str());
}

TEST(Sweep, SameSeedsSameLinesWhateverTheJobs) {
    const std::string a = temp_path("j1.jsonl"), b = temp_path("j2.jsonl");
    std::remove(a.c_str());
    std::remove(b.c_str());
    const std::atomic<bool> stop{false};
    SweepOptions o;
    o.first_seed = 5;
    o.last_seed = 8;
    o.duration_s = 30;
    o.out = a;
    o.jobs = 1;
    run_sweep(o, stop, nullptr);
    o.out = b;
    o.jobs = 3;
    run_sweep(o, stop, nullptr);
    // Identical but for the wall time each mission took.
    const auto strip = [](std::string s) {
        std::string r;
        std::istringstream in(s);
        for (std::string line; std::getline(in, line);) r += line.substr(0, line.find("\"wall_s\"")) + "\n";
        return r;
    };
    EXPECT_EQ(strip(slurp(a)), strip(slurp(b)));
    std::remove(a.c_str());
    std::remove(b.c_str());
}

TEST(Sweep, StoppedMidSweepItKeepsWholeLinesAndResumes) {
    const std::string out = temp_path("stop.jsonl");
    std::remove(out.c_str());
    SweepOptions o;
    o.first_seed = 1;
    o.last_seed = 50;
    o.duration_s = 5;
    o.jobs = 1; // one mission at a time: the stop lands between two, always the same two
    o.out = out;
    // Stopped (as SIGINT does) from the progress report of the second mission.
    std::atomic<bool> stop{false};
    std::size_t reports = 0;
    const auto stop_after_two = [&](const SweepProgress& p) {
        ++reports;
        EXPECT_EQ(p.total, 50u);
        if (p.done == 2) stop.store(true);
    };
    EXPECT_EQ(run_sweep(o, stop, stop_after_two), 2u);
    EXPECT_EQ(reports, 2u) << "a mission started after the stop";
    // Two whole mission lines, seeds 1 and 2, and nothing half-written.
    const std::string text = slurp(out);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
    EXPECT_EQ(seeds_done(out, "fixed", ""), (std::set<std::uint64_t>{1, 2}));
    EXPECT_EQ(slurp(out), text) << "seeds_done found a line to cut";
    // Run again: it goes on from seed 3.
    o.last_seed = 4;
    stop.store(false);
    EXPECT_EQ(run_sweep(o, stop, nullptr), 2u);
    EXPECT_EQ(seeds_done(out, "fixed", ""), (std::set<std::uint64_t>{1, 2, 3, 4}));
    // Stopped before it starts: nothing run, nothing written.
    stop.store(true);
    o.last_seed = 50;
    EXPECT_EQ(run_sweep(o, stop, nullptr), 0u);
    EXPECT_EQ(seeds_done(out, "fixed", "").size(), 4u);
    std::remove(out.c_str());
}

TEST(SweepReport, ABadLineIsNamed) {
    const std::string out = temp_path("bad.jsonl");
    { std::ofstream(out) << "\n{\"chart\": \"fixed\"}\n"; }
    try {
        read_sweeps({out});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), out + ":2: no 'delivered'");
    }
    std::remove(out.c_str());
}

namespace {
// A sweep line of `chart` with these per-row tick counts (or none).
std::string line_with_rows(const std::string& chart, const std::string& rows, int seed = 1) {
    return "{\"chart\":\"" + chart + "\",\"seed\":" + std::to_string(seed) + ",\"delivered\":0,\"objects\":9,\"collection_s\":[],\"failures\":[]" +
           (rows.empty() ? "" : ",\"rows\":" + rows) + "}\n";
}
// "[n0,n1,...]": `rows` zeros but for the given (row, ticks).
std::string counts(std::size_t rows, const std::vector<std::pair<std::size_t, int>>& fired) {
    std::vector<int> v(rows, 0);
    for (const auto& [row, n] : fired) v[row] = n;
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
    return s + "]";
}
} // namespace

TEST(SweepReport, TheGoalTableGivesEveryRateWithItsWilsonInterval) {
    const std::string out = temp_path("goal.jsonl");
    // Two missions of 9 objects: one brings all home, the other 6 and escapes, with one object lost and two re-collections.
    {
        std::ofstream(out) << "{\"chart\":\"fixed\",\"seed\":1,\"delivered\":9,\"objects\":9,\"collection_s\":[100],\"failures\":[]}\n"
                           << "{\"chart\":\"fixed\",\"seed\":2,\"delivered\":6,\"objects\":9,\"collection_s\":[100],\"failures\":["
                              "{\"kind\":\"escaped\",\"t\":1,\"why\":\"\",\"x_dm\":0,\"y_dm\":0},"
                              "{\"kind\":\"lost\",\"t\":1,\"why\":\"\",\"x_dm\":0,\"y_dm\":0},"
                              "{\"kind\":\"re-collected\",\"t\":1,\"why\":\"\",\"x_dm\":0,\"y_dm\":0},"
                              "{\"kind\":\"re-collected\",\"t\":2,\"why\":\"\",\"x_dm\":0,\"y_dm\":0}]}\n";
    }
    const std::string table = format_goal_table(read_sweeps({out}));
    const auto ci = [](int k, int n) {
        const auto [lo, hi] = wilson95(k, n);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.1f%% (%.1f-%.1f)", 100.0 * k / n, 100 * lo, 100 * hi);
        return std::string(buf);
    };
    const std::string row = "| fixed | 2 | " + ci(15, 18) + " | " + ci(1, 2) + " | 100 s (+-0) | " + ci(1, 2) + " | " + ci(0, 2) +
                            " | " + ci(1, 18) + " | 1.00 |\n";
    EXPECT_NE(table.find(row), std::string::npos) << table << "wanted: " << row;
    EXPECT_EQ(table.rfind("| chart / scenario | missions | objects home | all home |", 0), 0u) << table;
    std::remove(out.c_str());
}

TEST(SweepReport, RowCoverageCountsMissionsPerRowAndNamesTheRows) {
    const auto chart = forager::make_chart("fixed");
    const auto& graph = chart->graph();
    const std::size_t n = graph.rows.size();
    const std::string out = temp_path("rows.jsonl");
    // Two missions: row 0 fires in both (5 and 2 ticks), the last row in one; every other row in neither.
    { std::ofstream(out) << line_with_rows("fixed", counts(n, {{0, 5}, {n - 1, 1}})) << line_with_rows("fixed", counts(n, {{0, 2}}), 2); }
    const auto groups = read_sweeps({out});
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].missions_with_rows, 2);
    ASSERT_EQ(groups[0].missions_fired.size(), n);
    EXPECT_EQ(groups[0].missions_fired[0], 2);
    EXPECT_EQ(groups[0].missions_fired[n - 1], 1);
    const std::string text = format_row_coverage(groups[0]);
    const auto named = [&](std::size_t i) {
        const auto& row = graph.rows[i];
        return graph.states[static_cast<std::size_t>(row.source)].path + " -> " +
               graph.states[static_cast<std::size_t>(row.target)].path + " [" + row.guard + "]";
    };
    EXPECT_NE(text.find("rows fired (missions of 2):\n"), std::string::npos) << text;
    EXPECT_NE(text.find("      0      2  " + named(0) + "\n"), std::string::npos) << text;
    EXPECT_NE(text.find(std::to_string(n - 1) + "      1  " + named(n - 1) + "\n"), std::string::npos) << text;
    std::string never = "rows no mission fired: 1";
    for (std::size_t i = 2; i + 1 < n; ++i) never += ", " + std::to_string(i);
    EXPECT_NE(text.find("  " + never + "\n"), std::string::npos) << text;
    EXPECT_NE(format_sweeps(groups).find(text), std::string::npos) << "forager report prints it";
    // Every row fired once: said so. Lines from before row coverage: said so.
    std::vector<std::pair<std::size_t, int>> all;
    for (std::size_t i = 0; i < n; ++i) all.push_back({i, 1});
    { std::ofstream(out) << line_with_rows("fixed", counts(n, all)); }
    EXPECT_NE(format_row_coverage(read_sweeps({out})[0]).find("  every row fired\n"), std::string::npos);
    { std::ofstream(out) << line_with_rows("fixed", ""); }
    EXPECT_EQ(format_row_coverage(read_sweeps({out})[0]), "  rows: no per-row counts in these lines\n");
    std::remove(out.c_str());
}

TEST(SweepReport, SweepLinesCarryRowCountsAndMargins) {
    const std::string out = temp_path("real-rows.jsonl");
    std::remove(out.c_str());
    SweepOptions o;
    o.first_seed = 1;
    o.last_seed = 2;
    o.duration_s = 60;
    o.out = out;
    const std::atomic<bool> stop{false};
    ASSERT_EQ(run_sweep(o, stop, nullptr), 2u);
    const auto groups = read_sweeps({out});
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].missions_with_rows, 2);
    EXPECT_EQ(groups[0].missions_fired.size(), forager::make_chart("fixed")->graph().rows.size());
    int fired = 0;
    for (int m : groups[0].missions_fired) fired += m;
    EXPECT_GT(fired, 10); // a minute of searching, grasping and turning
    const std::string text = slurp(out);
    EXPECT_NE(text.find("\"margins\":{\"battery-home\":"), std::string::npos) << text.substr(0, 300);
    std::remove(out.c_str());
}

TEST(Sweep, OverASpaceEachSeedRunsTheWorldItDraws) {
    const std::string space = std::string(FORAGER_SCENARIOS) + "/../spaces/paper-family.toml";
    const Space sp = load_space(space);
    // The seed decides the world: the same seed, the same text; another seed, another arena.
    EXPECT_EQ(scenario_at_seed(sp, 11), scenario_at_seed(sp, 11));
    const Scenario a = parse_scenario(scenario_at_seed(sp, 11), space), b = parse_scenario(scenario_at_seed(sp, 12), space);
    EXPECT_NE(a.arena.width, b.arena.width);
    EXPECT_GE(a.arena.width, 12.0);
    EXPECT_LE(a.arena.width, 24.0);
    EXPECT_EQ(a.params.seed, 11u);
    const std::string out = temp_path("space.jsonl");
    std::remove(out.c_str());
    const std::atomic<bool> stop{false};
    SweepOptions o;
    o.first_seed = 11;
    o.last_seed = 12;
    o.duration_s = 20;
    o.space = space;
    o.out = out;
    ASSERT_EQ(run_sweep(o, stop, nullptr), 2u);
    EXPECT_EQ(run_sweep(o, stop, nullptr), 0u) << "a space's seeds resume like a scenario's";
    const auto groups = read_sweeps({out});
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].scenario, space);
    EXPECT_EQ(groups[0].objects, static_cast<long>(a.arena.objects.size() + b.arena.objects.size()));
    std::remove(out.c_str());
}

namespace {
// A mission line of `chart` and `seed` delivering `delivered` of 9, with a shard tag when `shard` is given.
std::string seed_line(std::uint64_t seed, int delivered, const std::string& shard = "", const std::string& seeds = "") {
    return "{\"chart\":\"fixed\",\"seed\":" + std::to_string(seed) + ",\"delivered\":" + std::to_string(delivered) +
           ",\"objects\":9,\"collection_s\":[],\"failures\":[]" +
           (shard.empty() ? "" : ",\"shard\":\"" + shard + "\",\"seeds\":\"" + seeds + "\"") + "}\n";
}
} // namespace

TEST(SweepMerge, ASeedInTwoPartsIsCountedOnceAndBothFilesAreNamed) {
    const std::string a = temp_path("dup-a.jsonl"), b = temp_path("dup-b.jsonl");
    { std::ofstream(a) << seed_line(1, 9) << seed_line(2, 9); }
    { std::ofstream(b) << seed_line(2, 0) << seed_line(3, 0); } // seed 2 again, with another result: the first counts
    SweepMerge m;
    const auto groups = read_sweeps({a, b}, &m);
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].missions, 3);
    EXPECT_EQ(groups[0].delivered, 18);
    EXPECT_EQ(merge_problems(m), (std::vector<std::string>{"fixed: 1 seed differs between " + a + " and " + b +
                                                           " (2): not the same mission (another duration, option or build?), "
                                                           "not one study; counted once, from " + a}));
    // The same line in two parts is a repeat.
    { std::ofstream(b) << seed_line(2, 9) << seed_line(3, 0); }
    SweepMerge same;
    EXPECT_EQ(read_sweeps({a, b}, &same)[0].missions, 3);
    EXPECT_EQ(merge_problems(same), (std::vector<std::string>{"fixed: 1 seed in both " + a + " and " + b + " (2): counted once, from " + a}));
    // The same file twice: every seed of it, once.
    SweepMerge twice;
    EXPECT_EQ(read_sweeps({a, a}, &twice)[0].missions, 2);
    EXPECT_EQ(merge_problems(twice), (std::vector<std::string>{"fixed: 2 seeds twice in " + a + " (1, 2): counted once, from " + a}));
    std::remove(a.c_str());
    std::remove(b.c_str());
}

TEST(SweepMerge, AMissingOrUnfinishedShardIsNamedWithTheFilesRead) {
    // Seeds 1-10 in 3 shards: 1 has 1, 4, 7, 10; 2 has 2, 5, 8; 3 (3, 6, 9) is missing.
    const std::string p1 = temp_path("part-1.jsonl"), p2 = temp_path("part-2.jsonl");
    { std::ofstream(p1) << seed_line(1, 9, "1/3", "1-10") << seed_line(4, 9, "1/3", "1-10") << seed_line(7, 9, "1/3", "1-10") << seed_line(10, 9, "1/3", "1-10"); }
    { std::ofstream(p2) << seed_line(2, 9, "2/3", "1-10") << seed_line(8, 9, "2/3", "1-10"); } // 5 not run yet
    SweepMerge m;
    EXPECT_EQ(read_sweeps({p1, p2}, &m)[0].missions, 6);
    EXPECT_EQ(merge_problems(m),
              (std::vector<std::string>{"fixed: shard 2/3 of seeds 1-10 has 2 of its 3 seeds (in " + p2 + "; missing 5): run it again to resume",
                                        "fixed: shard 3/3 of seeds 1-10 is missing (3 seeds: 3, 6, 9): no line of it in " + p1 + ", " + p2}));
    // Whole: no problem. More shards than seeds: the empty ones are not missing.
    { std::ofstream(p2) << seed_line(2, 9, "2/3", "1-10") << seed_line(5, 9, "2/3", "1-10") << seed_line(8, 9, "2/3", "1-10")
                        << seed_line(3, 9, "3/3", "1-10") << seed_line(6, 9, "3/3", "1-10") << seed_line(9, 9, "3/3", "1-10")
                        << seed_line(20, 9, "1/5", "20-21") << seed_line(21, 9, "2/5", "20-21"); }
    SweepMerge whole;
    EXPECT_EQ(read_sweeps({p1, p2}, &whole)[0].missions, 12);
    EXPECT_EQ(merge_problems(whole), std::vector<std::string>{});
    // A tag that is not I/N with A-B is named like any bad line.
    { std::ofstream(p2) << seed_line(2, 9, "4/3", "1-10"); }
    try {
        read_sweeps({p2});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), p2 + ":1: 'shard' is not I/N with 'seeds' A-B");
    }
    // ... and so is a range no study has (it would be walked seed by seed).
    { std::ofstream(p2) << seed_line(2, 9, "2/3", "1-18446744073709551615"); }
    EXPECT_THROW(read_sweeps({p2}), std::runtime_error);
    // A shard of a million seeds with one line: counted, not listed.
    { std::ofstream(p2) << seed_line(2, 9, "2/3", "1-3000000"); }
    SweepMerge big;
    read_sweeps({p2}, &big);
    const auto problems = merge_problems(big);
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_EQ(problems[0], "fixed: shard 1/3 of seeds 1-3000000 is missing (1000000 seeds: 1, 4, 7, 10, 13, ...): no line of it in " + p2);
    EXPECT_EQ(problems[1], "fixed: shard 2/3 of seeds 1-3000000 has 1 of its 1000000 seeds (in " + p2 +
                               "; missing 5, 8, 11, 14, 17, ...): run it again to resume");
    std::remove(p1.c_str());
    std::remove(p2.c_str());
}

TEST(SweepMerge, ShardedLinesSayTheirShardAndSeedsAndOnlyThey) {
    const std::string a = temp_path("tag-1.jsonl"), whole = temp_path("tag-whole.jsonl");
    std::remove(a.c_str());
    std::remove(whole.c_str());
    SweepOptions o;
    o.first_seed = 3;
    o.last_seed = 5;
    o.duration_s = 5;
    o.shard_index = 2;
    o.shard_count = 2;
    o.out = a;
    const std::atomic<bool> stop{false};
    ASSERT_EQ(run_sweep(o, stop, nullptr), 1u); // seed 4
    EXPECT_NE(slurp(a).find("\"seed\":4,\"seeds\":\"3-5\",\"shard\":\"2/2\""), std::string::npos) << slurp(a).substr(0, 400);
    o.shard_index = o.shard_count = 1;
    o.out = whole;
    ASSERT_EQ(run_sweep(o, stop, nullptr), 3u);
    EXPECT_EQ(slurp(whole).find("shard"), std::string::npos) << "an unsharded sweep's lines are as before";
    std::remove(a.c_str());
    std::remove(whole.c_str());
}
