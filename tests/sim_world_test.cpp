// The simulated world against hand-computed cases: the motor model, each
// sensor, the gripper, and determinism of a whole mission.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/mission.hpp"
#include "sim/world.hpp"

using namespace forager;
using namespace forager::sim;

namespace {

Arena empty_arena(Vec start, double heading) {
    Arena a;
    a.robot_start = start;
    a.robot_heading = heading;
    return a;
}
RobotSpec quiet() {
    RobotSpec s;
    s.light_noise = 0;
    s.us_noise_cm = 0;
    return s;
}
void run(World& w, double seconds, MotorCommand cmd) {
    for (int i = 0; i < static_cast<int>(seconds * 60 + 0.5); ++i) w.step(1.0 / 60, cmd);
}
// Rim speed at power p: p% of 1050 deg/s on a 28 mm radius wheel, in dm/s.
double rim(int p) { return p / 100.0 * 1050 * kPi / 180 * 0.28; }
} // namespace

TEST(SimKinematics, StraightRunMatchesTheMotorModel) {
    World w(empty_arena({0, 0}, 0), quiet(), 1);
    run(w, 2.0, {30, 30, 0});
    // v t minus what the 0.1 s first-order lag loses (v * tau).
    const double expected = rim(30) * 2.0 - rim(30) * 0.1;
    EXPECT_NEAR(w.pose().x, expected, 0.03 * expected);
    EXPECT_NEAR(w.pose().y, 0.0, 0.01);
    EXPECT_NEAR(w.wheel_speed_left(), rim(30), 0.01);
}

TEST(SimKinematics, TurnInPlaceRateMatchesTheTrack) {
    World w(empty_arena({0, 0}, 0), quiet(), 1);
    run(w, 1.0, {-30, 30, 0});
    const double omega = 2 * rim(30) / 1.2; // rad/s for a 12 cm track
    EXPECT_NEAR(w.pose().heading, omega * (1.0 - 0.1), 0.05 * omega);
    EXPECT_NEAR(w.pose().x, 0.0, 0.02);
}

TEST(SimSensors, FloorLightIsBlackOnTheLineWhiteBesideGreyAtTheEdge) {
    // Facing south with the floor sensor (8.5 cm ahead) over the bottom line's centre.
    World on(empty_arena({0, -6.0 + 0.85}, -kPi / 2), quiet(), 1);
    EXPECT_NEAR(on.sense().floor_light, 5.0, 0.5);
    World white(empty_arena({0, -3.0}, -kPi / 2), quiet(), 1);
    EXPECT_NEAR(white.sense().floor_light, 75.0, 0.5);
    World edge(empty_arena({0, -6.0 + 0.1 + 0.85}, -kPi / 2), quiet(), 1); // at the inner edge
    EXPECT_NEAR(edge.sense().floor_light, 40.0, 1.0);
}

TEST(SimSensors, UltrasonicMeasuresTheHive) {
    // Sensor at the front (9 cm ahead), facing south; the hive (corner, centre
    // (8.7, -5.7), half 0.75) has its top face at y = -4.95 dm.
    World w(empty_arena({3.0, -2.0}, -kPi / 2), quiet(), 1);
    EXPECT_DOUBLE_EQ(w.sense().ultrasonic_cm, 255.0) << "nothing ahead";
    World h(empty_arena({8.7, -2.0}, -kPi / 2), quiet(), 1);
    EXPECT_NEAR(h.sense().ultrasonic_cm, (4.95 - 2.0 - 0.9) * 10, 0.5);
}

TEST(SimSensors, UltrasonicPassesOverALowObstacleAndSeesATallOne) {
    // The beam looks slightly upward (paper, section 4): a 10 cm obstacle is
    // not the hive; a 30 cm one echoes. Obstacle face at y = 1.0, robot front at 0.
    Arena a = empty_arena({0.0, -0.9}, kPi / 2);
    a.obstacles = {{{0.0, 2.0}, 1.0, 1.0, 1.0}};
    World low(a, quiet(), 1);
    EXPECT_DOUBLE_EQ(low.sense().ultrasonic_cm, 255.0);
    a.obstacles[0].height = 3.0;
    World tall(a, quiet(), 1);
    EXPECT_NEAR(tall.sense().ultrasonic_cm, 10.0, 0.5);
}

TEST(SimSensors, GripperLightSeesAnObjectInTheJaws) {
    Arena a = empty_arena({0, 0}, 0);
    a.objects = {{1.2, 0.0}};
    World w(a, quiet(), 1);
    EXPECT_NEAR(w.sense().gripper_light, 80.0, 0.5);
    a.objects = {{2.5, 0.0}};
    World far(a, quiet(), 1);
    EXPECT_NEAR(far.sense().gripper_light, 10.0, 0.5);
}

TEST(SimSensors, BumperPressesOnTheObstacle) {
    Arena a = empty_arena({0, 0}, 0);
    a.obstacles = {{{2.2, 0.0}, 1.0, 1.0}};
    World w(a, quiet(), 1);
    EXPECT_FALSE(w.sense().touch);
    run(w, 2.0, {30, 30, 0});
    EXPECT_TRUE(w.sense().touch);
    EXPECT_LT(w.pose().x, 0.3) << "the obstacle stops the robot";
}

TEST(SimGripper, PicksCarriesAndDropsAnObject) {
    Arena a = empty_arena({0, 0}, 0);
    a.objects = {{1.2, 0.0}};
    World w(a, quiet(), 1);
    run(w, 1.0, {0, 0, 50});
    ASSERT_EQ(w.held_object(), 0);
    run(w, 2.0, {30, 30, 0});
    EXPECT_NEAR(w.object(0).x - w.pose().x, 1.2, 0.1) << "carried in the jaws";
    EXPECT_GT(w.object(0).x, 3.0);
    run(w, 1.0, {0, 0, -50});
    EXPECT_EQ(w.held_object(), -1);
    const double dropped = w.object(0).x;
    run(w, 1.0, {-30, -30, 0});
    EXPECT_NEAR(w.object(0).x, dropped, 0.05) << "left behind when the robot backs off";
}

TEST(SimBattery, DrainsWithMotorLoad) {
    World idle(empty_arena({0, 0}, 0), quiet(), 1), busy(empty_arena({0, 0}, 0), quiet(), 1);
    run(idle, 10.0, {0, 0, 0});
    run(busy, 10.0, {100, 100, 0});
    EXPECT_DOUBLE_EQ(idle.battery_mv(), 8000.0);
    EXPECT_NEAR(busy.battery_mv(), 8000.0 - 10.0, 0.01);
}

TEST(SimMission, SameSeedSameTraceByteForByte) {
    MissionOptions o;
    o.duration_s = 60;
    auto read = [](const std::string& p) {
        std::stringstream s;
        s << std::ifstream(p).rdbuf();
        return s.str();
    };
    // Names of this process's own: another build's test may run at the same time.
    const std::string stem = ::testing::TempDir() + "forager-mission-" + std::to_string(::getpid());
    const std::string a = stem + "-a.csv", b = stem + "-b.csv", c = stem + "-c.csv";
    Params p;
    o.trace_csv = a;
    run_mission(default_arena(7), p, RobotSpec{}, o);
    o.trace_csv = b;
    run_mission(default_arena(7), p, RobotSpec{}, o);
    p.seed = 8;
    o.trace_csv = c;
    run_mission(default_arena(8), p, RobotSpec{}, o);
    const std::string ta = read(a);
    EXPECT_GT(ta.size(), 1000u);
    EXPECT_EQ(ta, read(b));
    EXPECT_NE(ta, read(c));
    for (const std::string& f : {a, b, c}) std::remove(f.c_str());
}

TEST(SimArena, DefaultPlacesNineObjectsAndAnObstacleInsideApart) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Arena a = default_arena(seed);
        ASSERT_EQ(a.objects.size(), 9u);
        ASSERT_EQ(a.obstacles.size(), 1u);
        for (std::size_t i = 0; i < a.objects.size(); ++i) {
            EXPECT_TRUE(inside(a, a.objects[i], 0.5));
            for (std::size_t j = i + 1; j < a.objects.size(); ++j)
                EXPECT_GT(std::hypot(a.objects[i].x - a.objects[j].x, a.objects[i].y - a.objects[j].y), 0.5);
        }
    }
}
