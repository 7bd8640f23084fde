// Search spaces (sim/space.hpp): each error at its file:line:col, points made
// by substitution parse to the world they say, and the shipped spaces load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/scenario.hpp"
#include "core/rng.hpp"
#include "sim/space.hpp"

using namespace forager::sim;

namespace {
// The one-line message of a space that must fail.
std::string error_of(const std::string& text) {
    try {
        parse_space(text, "s.toml");
    } catch (const ScenarioError& e) {
        return e.what();
    }
    return "(no error)";
}
Scenario at(const Space& s, const std::vector<double>& values, std::uint64_t seed = 1) {
    return parse_scenario(scenario_text(s, values, seed), s.name);
}
} // namespace

TEST(Space, MalformedRanges) {
    EXPECT_EQ(error_of("[arena]\nwidth_cm = []\n"), "s.toml:2:12: arena.width_cm: an empty range; a range is [min, max]");
    EXPECT_EQ(error_of("[arena]\nwidth_cm = [120]\n"), "s.toml:2:12: arena.width_cm: a range is [min, max], two numbers");
    EXPECT_EQ(error_of("[arena]\nwidth_cm = [1, 2, 3]\n"), "s.toml:2:12: arena.width_cm: a range is [min, max], two numbers");
    EXPECT_EQ(error_of("[arena]\nwidth_cm = [1, \"2\"]\n"), "s.toml:2:12: arena.width_cm: a range is [min, max], two numbers");
    EXPECT_EQ(error_of("[arena]\nwidth_cm = [240, 120]\n"), "s.toml:2:12: arena.width_cm: min 240 is above max 120");
    EXPECT_EQ(error_of("[arena]\nwidth_cm = [nan, 120]\n"), "s.toml:2:12: arena.width_cm: a range's ends are finite numbers");
    EXPECT_EQ(error_of("[arena\n").rfind("s.toml:1:7: ", 0), 0u) << error_of("[arena\n");
}

TEST(Space, RangesOnKeysThatTakeNoNumber) {
    EXPECT_EQ(error_of("[controller]\n  exit_turn_random = [0, 1]\n"),
              "s.toml:2:22: controller.exit_turn_random takes no number: it cannot be a range");
    EXPECT_EQ(error_of("arena = [1, 2]\n"), "s.toml:1:9: arena takes no number: it cannot be a range");
    EXPECT_EQ(error_of("seed = [1, 9]\n"), "s.toml:1:8: seed: the search sets the seed; it cannot be a range");
    EXPECT_EQ(error_of("[arena]\nrandom_objects = [6, 8.5]\n"),
              "s.toml:2:18: arena.random_objects takes an integer: 8.5 is not a whole number");
}

TEST(Space, UnknownKeysAndBoundsAreTheScenarioReadersAtTheRange) {
    EXPECT_EQ(error_of("[arena]\nwidht_cm = [120, 240]\n"), "s.toml:2:1: unknown key 'arena.widht_cm'");
    // The low end is out of bounds, then the high end: the error stands at the range's '['.
    EXPECT_EQ(error_of("[arena]\nheight_cm = 90\nwidth_cm = [10, 240]  # too small\n"),
              "s.toml:3:12: arena.width_cm = 10 is outside 20..100000");
    EXPECT_EQ(error_of("[controller]\nturn_power = [50, 200]\n"), "s.toml:2:14: controller.turn_power = 200 is outside 0..100");
    EXPECT_EQ(error_of("[[obstacle]]\nx_cm = 0\ny_cm = [0, 1e7]\n"), "s.toml:3:8: obstacle.y_cm = 1e+07 is outside -1e+06..1e+06");
}

TEST(Space, HowValuesFitIsLeftToEachPoint) {
    // At the low end the object lies outside a 60 cm area: the space is valid, that point is not.
    const Space s = parse_space("[arena]\nwidth_cm = [60, 200]\n[[object]]\nx_cm = 40\ny_cm = 0\n", "s.toml");
    ASSERT_EQ(s.dims.size(), 1u);
    EXPECT_THROW(scenario_text(s, {60}, 1), ScenarioError);
    EXPECT_NO_THROW(scenario_text(s, {200}, 1));
}

TEST(Space, SubstitutionKeepsLinesCommentsAndColumns) {
    const std::string text =
        "# a family\n"
        "[arena]\n"
        "width_cm = [120, 240]   # wide\n"
        "height_cm = [\n"
        "  90,\n"
        "  160]\n"
        "corner_radius_cm = [10.5, 30]\n";
    const Space s = parse_space(text, "f.toml");
    ASSERT_EQ(s.dims.size(), 3u);
    EXPECT_EQ(s.dims[0].key, "arena.width_cm") << "file order, not the table's key order";
    EXPECT_EQ(s.dims[1].key, "arena.height_cm");
    EXPECT_EQ(s.dims[2].key, "arena.corner_radius_cm");
    EXPECT_EQ(s.dims[0].line, 3);
    EXPECT_EQ(s.dims[0].column, 12);
    EXPECT_FALSE(s.dims[2].integer) << "a length takes any number";
    EXPECT_EQ(scenario_text(s, {150, 100.25, 12.5}, 7),
              "seed = 7\n"
              "# a family\n"
              "[arena]\n"
              "width_cm = 150          # wide\n" // the comment stays in its column
              "height_cm = 100.25\n"
              "\n"
              "\n"
              "corner_radius_cm = 12.5\n");
    const Scenario sc = at(s, {150, 100.25, 12.5}, 7);
    EXPECT_DOUBLE_EQ(sc.arena.width, 15.0);
    EXPECT_DOUBLE_EQ(sc.arena.height, 10.025);
    EXPECT_DOUBLE_EQ(sc.arena.corner_radius, 1.25);
    EXPECT_EQ(sc.params.seed, 7u);
    // Clamped to each range.
    const Scenario lo = at(s, {0, -5, 1e9});
    EXPECT_DOUBLE_EQ(lo.arena.width, 12.0);
    EXPECT_DOUBLE_EQ(lo.arena.height, 9.0);
    EXPECT_DOUBLE_EQ(lo.arena.corner_radius, 3.0);
}

TEST(Space, TheSeedIsReplacedWhereItStands) {
    const Space s = parse_space("seed = 3   # the file's\nduration_s = [60, 120]\n", "s.toml");
    ASSERT_TRUE(s.has_seed);
    EXPECT_EQ(scenario_text(s, {90}, 12345), "seed = 12345   # the file's\nduration_s = 90\n");
    // A space with no range is one scenario.
    const Space one = parse_space("[arena]\nwidth_cm = 150\n", "s.toml");
    EXPECT_TRUE(one.dims.empty());
    EXPECT_EQ(scenario_text(one, {}, 4), "seed = 4\n[arena]\nwidth_cm = 150\n");
    EXPECT_THROW(scenario_text(one, {1}, 4), std::invalid_argument);
    EXPECT_THROW(scenario_text(s, {std::nan("")}, 4), std::invalid_argument);
    EXPECT_NO_THROW(scenario_text(s, {90}, 9223372036854775807u));
    EXPECT_THROW(scenario_text(s, {90}, 9223372036854775808u), std::invalid_argument);
}

TEST(Space, NumbersReadBackExactly) {
    for (double v : {0.1, 1.0 / 3, 123.456, -0.0625, 1e-7, 2.5e20}) EXPECT_EQ(std::strtod(format_value(v, false).c_str(), nullptr), v);
    EXPECT_EQ(format_value(0.1, false), "0.1");
    EXPECT_EQ(format_value(7.0, true), "7");
    const Space s = parse_space("[controller]\nedge_gain = [0.5, 0.9]\n", "s.toml");
    EXPECT_EQ(at(s, {1.0 / 3 + 0.4}).params.edge_gain, 1.0 / 3 + 0.4);
}

TEST(Space, IntegerRanges) {
    const Space s = parse_space("[arena]\nrandom_objects = [6, 12]\nwidth_cm = [150, 200]\n[controller]\nedge_speed = [20.0, 40]\n", "s.toml");
    ASSERT_EQ(s.dims.size(), 3u);
    EXPECT_TRUE(s.dims[0].integer);
    EXPECT_FALSE(s.dims[1].integer) << "integer ends on a length are still a continuous range";
    EXPECT_TRUE(s.dims[2].integer) << "whole floats on an integer key";
    const Scenario sc = at(s, {7.6, 180.5, 33.2});
    EXPECT_EQ(sc.arena.objects.size(), 8u);
    EXPECT_DOUBLE_EQ(sc.arena.width, 18.05);
    EXPECT_EQ(sc.params.edge_speed, 33);
    EXPECT_NE(scenario_text(s, {7.6, 180.5, 33.2}, 1).find("edge_speed = 33\n"), std::string::npos) << "written as an integer";
    EXPECT_EQ(at(s, {100, 180, 0}).arena.objects.size(), 12u) << "clamped";
}

TEST(Space, NominalIsTheDefaultScenariosValueElseLo) {
    const Space s = parse_space(
        "[arena]\nwidth_cm = [120, 240]\nrandom_objects = [6, 12]\nobstacle_size_cm = [25, 30]\n"
        "[controller]\nedge_gain = [0.5, 0.9]\n[[obstacle]]\nx_cm = [-40, 40]\ny_cm = 0\n[[obstacle]]\nx_cm = 0\ny_cm = [-30, 30]\n",
        "s.toml");
    ASSERT_EQ(s.dims.size(), 6u);
    EXPECT_EQ(s.dims[0].nominal, 180);
    EXPECT_EQ(s.dims[1].nominal, 9);
    EXPECT_EQ(s.dims[2].nominal, 25) << "the default 20 clamped into the range";
    EXPECT_EQ(s.dims[3].nominal, 0.7);
    EXPECT_EQ(s.dims[4].key, "obstacle[0].x_cm");
    EXPECT_EQ(s.dims[4].nominal, -40) << "the default scenario lists no obstacle";
    EXPECT_EQ(s.dims[5].key, "obstacle[1].y_cm");
    EXPECT_EQ(s.dims[5].line, 12);
    // Converted back to the file's units without rounding noise.
    EXPECT_EQ(parse_space("[robot]\nheading_deg = [140, 160]\n", "s.toml").dims[0].nominal, 150);
}

TEST(Arena, LinePointRunsAlongTheLineCounterClockwiseFromTheBottomsMiddle) {
    Arena a;
    const Vec start = line_point(a, 0);
    EXPECT_NEAR(start.x, 0, 1e-12);
    EXPECT_NEAR(start.y, -a.height / 2, 1e-12);
    const Vec half = line_point(a, 0.5);
    EXPECT_NEAR(half.x, 0, 1e-9);
    EXPECT_NEAR(half.y, a.height / 2, 1e-9);
    const Vec quarter = line_point(a, 0.25);
    EXPECT_NEAR(line_distance(a, quarter), 0, 1e-9);
    EXPECT_GT(quarter.x, a.width / 2 - a.corner_radius) << "counter-clockwise: the right side or its corner";
    // Every point on the line, each step as long as the last (length 2(w - 2r) + 2(h - 2r) + 2 pi r).
    for (double r : {0.0, 2.0, 6.0}) {
        a.corner_radius = r;
        const double length = 2 * (a.width - 2 * r) + 2 * (a.height - 2 * r) + 2 * kPi * r;
        Vec prev = line_point(a, 0);
        for (int i = 1; i <= 1000; ++i) {
            const Vec p = line_point(a, i / 1000.0 - (i == 1000 ? 1e-12 : 0));
            EXPECT_NEAR(line_distance(a, p), 0, 1e-9) << r << " " << i;
            const double step = std::hypot(p.x - prev.x, p.y - prev.y);
            EXPECT_LE(step, length / 1000 + 1e-9) << r << " " << i;
            EXPECT_GT(step, length / 1000 * (r > 0 ? 0.99 : 0.7)) << r << " " << i;
            prev = p;
        }
    }
}

TEST(Scenario, HiveAlongTheLine) {
    for (double f : {0.0, 0.25, 0.5, 0.8}) {
        const Scenario sc = parse_scenario("[arena]\nwidth_cm = 150\n[hive]\nalong_line = " + format_value(f, false) + "\n", "s.toml");
        EXPECT_NEAR(line_distance(sc.arena, sc.arena.hive.center), 0, 1e-9) << f;
    }
    EXPECT_NEAR(parse_scenario("[hive]\nalong_line = 0.5\n", "s.toml").arena.hive.center.y, 6.0, 1e-9);
    const auto error_of_scenario = [](const std::string& text) -> std::string {
        try {
            parse_scenario(text, "s.toml");
        } catch (const ScenarioError& e) {
            return e.what();
        }
        return "(no error)";
    };
    EXPECT_EQ(error_of_scenario("[hive]\nx_cm = 10\nalong_line = 0.5\n"),
              "s.toml:3:14: hive.along_line places the hive: give it or x_cm, y_cm, not both");
    EXPECT_EQ(error_of_scenario("[hive]\nalong_line = 1\n"), "s.toml:2:14: hive.along_line = 1 is a whole round: a fraction of the line is below 1");
    EXPECT_EQ(error_of_scenario("[hive]\nalong_line = -0.1\n"), "s.toml:2:14: hive.along_line = -0.1 is outside 0..1");
    EXPECT_EQ(error_of_scenario("[robot]\nstart = \"away\"\n"), "s.toml:2:9: robot.start = \"away\": the one named start is \"home\"");
    EXPECT_EQ(error_of_scenario("[robot]\nheading_deg = 90\nstart = \"home\"\n"),
              "s.toml:3:9: robot.start places the robot: give it or x_cm, y_cm, heading_deg, not both");
    EXPECT_EQ(error_of_scenario("[faults]\ntouch_stuck_to_s = 5\n"), "s.toml:2:20: faults: touch_stuck_from_s and touch_stuck_to_s go together");
    EXPECT_EQ(error_of_scenario("[faults]\ntouch_stuck_from_s = 9\ntouch_stuck_to_s = 5\n"),
              "s.toml:1:1: faults: touch_stuck_from_s is after touch_stuck_to_s");
    EXPECT_EQ(error_of_scenario("[faults]\ndrop_rate = 2\n"), "s.toml:2:13: faults.drop_rate = 2 is outside 0..1");
    EXPECT_EQ(error_of_scenario("[faults]\nbattery_start_mv = 0\n"), "s.toml:2:20: faults.battery_start_mv = 0 is outside 1..10000");
}

TEST(Scenario, StartAtHome) {
    // The default hive: about the default start (60, -35) cm, heading 150 degrees.
    const Scenario sc = parse_scenario("[robot]\nstart = \"home\"\n", "s.toml");
    const Arena& a = sc.arena;
    EXPECT_NEAR(std::hypot(a.robot_start.x - a.hive.center.x, a.robot_start.y - a.hive.center.y), 3.5, 1e-9);
    EXPECT_NEAR(a.robot_start.x, 5.77, 0.01);
    EXPECT_NEAR(a.robot_start.y, -3.78, 0.01);
    EXPECT_NEAR(a.robot_heading * 180 / kPi, 146.77, 0.01);
    // Facing the centre from a hive at the top's middle; the random layout kept away from that start.
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Scenario top = parse_scenario("seed = " + std::to_string(seed) + "\n[hive]\nalong_line = 0.5\n[robot]\nstart = \"home\"\n", "s.toml");
        EXPECT_NEAR(top.arena.robot_start.x, 0, 1e-9);
        EXPECT_NEAR(top.arena.robot_start.y, 2.5, 1e-9);
        EXPECT_NEAR(top.arena.robot_heading, -kPi / 2, 1e-9);
        for (const Vec& o : top.arena.objects)
            EXPECT_GE(std::hypot(o.x - top.arena.robot_start.x, o.y - top.arena.robot_start.y), 1.5) << seed;
        for (const Box& b : top.arena.obstacles)
            EXPECT_GE(std::hypot(b.center.x - top.arena.robot_start.x, b.center.y - top.arena.robot_start.y), 1.5) << seed;
    }
}

TEST(Scenario, FaultsTableReachesTheMission) {
    const Scenario sc = parse_scenario(
        "duration_s = 20\n[faults]\nnoise_scale = 2\ndrop_rate = 0.1\ntouch_stuck_from_s = 3\ntouch_stuck_to_s = 4\n"
        "motor_imbalance = 0.9\nbattery_start_mv = 7500\n",
        "s.toml");
    EXPECT_EQ(sc.faults.noise_scale, 2);
    EXPECT_EQ(sc.faults.drop_rate, 0.1);
    EXPECT_EQ(sc.faults.touch_stuck_from_s, 3);
    EXPECT_EQ(sc.faults.touch_stuck_to_s, 4);
    EXPECT_EQ(sc.faults.motor_imbalance, 0.9);
    EXPECT_EQ(sc.faults.battery_start_mv, 7500);
    EXPECT_FALSE(parse_scenario("", "s.toml").faults.any()) << "no [faults]: none";
    // The same Faults the mission takes: a right wheel at a tenth of its power drives another path.
    MissionOptions plain, faulty;
    plain.duration_s = faulty.duration_s = sc.duration_s;
    faulty.faults = sc.faults;
    const MissionResult r0 = run_mission(sc.arena, sc.params, sc.robot, plain);
    const MissionResult r1 = run_mission(sc.arena, sc.params, sc.robot, faulty);
    EXPECT_GT(std::abs(r0.distance_dm - r1.distance_dm), 1.0) << r0.distance_dm << " " << r1.distance_dm;
}

namespace {
const std::string kSpaces = std::string(FORAGER_SCENARIOS) + "/../spaces";

// Of `n` points drawn uniformly from `s` (each with its own layout seed), how many are no valid world.
int invalid_points(const Space& s, int n, std::string& first_error) {
    forager::Rng rng = forager::Rng::seeded(2024, 1);
    int invalid = 0;
    for (int i = 0; i < n; ++i) {
        std::vector<double> v;
        for (const Dimension& d : s.dims) v.push_back(d.lo + (d.hi - d.lo) * rng.unit());
        try {
            scenario_text(s, v, static_cast<std::uint64_t>(i + 1));
        } catch (const ScenarioError& e) {
            if (invalid++ == 0) first_error = e.what();
        }
    }
    return invalid;
}
} // namespace

TEST(Space, ShippedSpacesLoadAndTheirPointsAreWorlds) {
    struct Shipped {
        const char* file;
        bool lo_is_a_world; // the all-min corner
        int invalid_of_200; // at most this many uniform points are no world
    };
    // paper-family's all-min corner is a 1.2 x 0.9 m arena with the hive at the bottom's middle: its
    // home area and the obstacle's lane leave no room for an obstacle (5 of these 200 points are so).
    for (const Shipped& sh : {Shipped{"paper-family.toml", false, 10}, Shipped{"default-arena.toml", true, 0}}) {
        const Space s = load_space(kSpaces + "/" + sh.file);
        ASSERT_FALSE(s.dims.empty()) << sh.file;
        std::vector<double> lo, hi, nominal;
        for (const Dimension& d : s.dims) {
            lo.push_back(d.lo);
            hi.push_back(d.hi);
            nominal.push_back(d.nominal);
        }
        for (std::uint64_t seed : {1, 2, 3}) {
            EXPECT_NO_THROW(scenario_text(s, hi, seed)) << sh.file << " seed " << seed;
            EXPECT_NO_THROW(scenario_text(s, nominal, seed)) << sh.file << " seed " << seed;
            if (sh.lo_is_a_world) EXPECT_NO_THROW(scenario_text(s, lo, seed)) << sh.file << " seed " << seed;
            else EXPECT_THROW(scenario_text(s, lo, seed), ScenarioError) << sh.file << " seed " << seed;
        }
        std::string first;
        const int invalid = invalid_points(s, 200, first);
        std::printf("%s: %zu dimensions, %d of 200 uniform points no world%s%s\n", sh.file, s.dims.size(), invalid,
                    invalid ? ", first: " : "", first.c_str());
        EXPECT_LE(invalid, sh.invalid_of_200) << first;
    }
}

TEST(Space, DefaultArenasNominalPointIsTheDefaultMission) {
    const Space s = load_space(kSpaces + "/default-arena.toml");
    std::vector<double> nominal;
    for (const Dimension& d : s.dims) nominal.push_back(d.nominal);
    const Scenario sc = parse_scenario(scenario_text(s, nominal, 5), s.name);
    const Scenario def = default_scenario(5);
    EXPECT_EQ(sc.arena.width, def.arena.width);
    EXPECT_EQ(sc.arena.height, def.arena.height);
    EXPECT_DOUBLE_EQ(sc.arena.hive.center.x, def.arena.hive.center.x); // 87 cm * 0.1 is 8.700000000000001
    EXPECT_EQ(sc.arena.robot_heading, def.arena.robot_heading);
    ASSERT_EQ(sc.arena.objects.size(), def.arena.objects.size());
    for (std::size_t i = 0; i < def.arena.objects.size(); ++i) EXPECT_EQ(sc.arena.objects[i].x, def.arena.objects[i].x) << i;
    EXPECT_EQ(sc.arena.obstacles[0].half_w, def.arena.obstacles[0].half_w);
    EXPECT_EQ(sc.robot.light_noise, def.robot.light_noise);
    EXPECT_EQ(sc.params.edge_gain, def.params.edge_gain);
    EXPECT_EQ(sc.params.edge_speed, def.params.edge_speed);
    EXPECT_FALSE(sc.faults.any());
}
