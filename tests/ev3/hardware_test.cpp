// forager-ev3's hardware layer on the host, against small fake sysfs trees:
// ports and config, attribute I/O, discovery by driver and port, set-up,
// readings, motor writes, stopping, the trace file and the run loop.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "ev3/brick.hpp"
#include "ev3/port_config.hpp"
#include "ev3/ports.hpp"
#include "ev3/run_loop.hpp"
#include "ev3/safety.hpp"
#include "ev3/sysfs.hpp"
#include "ev3/trace_file.hpp"
#include "statecharts/charts.hpp"

namespace fs = std::filesystem;
using namespace forager;
using namespace forager::ev3;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

// A temporary sysfs class tree, removed at the end of each test.
class Ev3Tree : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "forager-ev3-test.XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        root = tmpl;
    }
    void TearDown() override { fs::remove_all(root); }

    fs::path motor(const std::string& name, const std::string& driver, const std::string& address) {
        const fs::path d = root / "tacho-motor" / name;
        spit(d / "driver_name", driver + "\n");
        spit(d / "address", address + "\n");
        for (const char* a : {"command", "stop_action", "polarity", "duty_cycle_sp"}) spit(d / a, "");
        return d;
    }
    fs::path sensor(const std::string& name, const std::string& driver, const std::string& address,
                    const std::string& modes, const std::string& value0, int decimals = 0) {
        const fs::path d = root / "lego-sensor" / name;
        spit(d / "driver_name", driver + "\n");
        spit(d / "address", address + "\n");
        spit(d / "modes", modes + "\n");
        spit(d / "mode", "X\n");
        spit(d / "decimals", std::to_string(decimals) + "\n");
        spit(d / "value0", value0 + "\n");
        return d;
    }
    // A whole robot on the default ports; N deliberately unrelated to ports,
    // old and new address styles mixed.
    void robot() {
        motor("motor0", "lego-ev3-l-motor", "ev3-ports:outB");
        motor("motor1", "lego-ev3-m-motor", "outC");
        motor("motor2", "lego-ev3-l-motor", "outA");
        sensor("sensor0", "lego-ev3-color", "ev3-ports:in3", "COL-REFLECT COL-AMBIENT COL-COLOR", "72");
        sensor("sensor1", "lego-ev3-touch", "in1", "TOUCH", "0");
        sensor("sensor2", "lego-ev3-us", "ev3-ports:in4", "US-DIST-CM US-DIST-IN", "1234", 1);
        sensor("sensor3", "lego-ev3-color", "in2", "COL-REFLECT COL-AMBIENT COL-COLOR", "9");
        spit(root / "power_supply/lego-ev3-battery/voltage_now", "7412000\n");
    }
    std::string get(const fs::path& p) {
        std::string s = slurp(p);
        while (!s.empty() && s.back() == '\n') s.pop_back();
        return s;
    }

    fs::path root;
};

TEST(Ev3Ports, BothAddressFormsNameThePort) {
    EXPECT_EQ(port_name("outA"), "outA");
    EXPECT_EQ(port_name("ev3-ports:outA"), "outA");
    EXPECT_EQ(port_name("ev3-ports:in4"), "in4");
    EXPECT_EQ(port_name("ev3-ports:in1:i2c1"), "in1:i2c1"); // an NXT I2C sensor is not an EV3 one
    EXPECT_TRUE(is_motor_port("outD"));
    EXPECT_FALSE(is_motor_port("outE"));
    EXPECT_FALSE(is_motor_port("in1"));
    EXPECT_TRUE(is_sensor_port("in4"));
    EXPECT_FALSE(is_sensor_port("in5"));
    EXPECT_FALSE(is_sensor_port("outA"));
}

TEST(Ev3PortConfig, KeysSetAndRefuseByName) {
    PortConfig c;
    set_port(c, "left", "ev3-ports:outD");
    set_port(c, "gripper-polarity", "inversed");
    set_port(c, "ultrasonic", "in1");
    EXPECT_EQ(c.left.port, "outD");
    EXPECT_EQ(c.gripper.polarity, Polarity::inversed);
    EXPECT_EQ(get_port(c, "ultrasonic"), "in1");
    try {
        set_port(c, "left", "in2");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "left: 'in2' is not a motor port (outA..outD)");
    }
    EXPECT_THROW(set_port(c, "touch", "outA"), std::invalid_argument);
    EXPECT_THROW(set_port(c, "right-polarity", "reversed"), std::invalid_argument);
    try {
        set_port(c, "lefty", "outA");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("unknown key 'lefty'"), std::string::npos);
    }
    // ultrasonic and touch both on in1 now
    try {
        check_ports(c);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "port in1 is given to both touch and ultrasonic");
    }
    EXPECT_NO_THROW(check_ports(PortConfig{}));
}

TEST(Ev3PortConfig, ShippedExampleIsTheDefaults) {
    PortConfig c;
    set_port(c, "left", "outD"); // the file must set it back
    read_port_config(c, FORAGER_EV3_CONF);
    const PortConfig d;
    for (const std::string& key : port_keys()) EXPECT_EQ(get_port(c, key), get_port(d, key)) << key;
}

TEST_F(Ev3Tree, ConfigFileErrorsNameFileAndLine) {
    const fs::path f = root / "ev3.conf";
    spit(f, "# ports\nleft = outB   # trailing comment\n\nright outA\n");
    PortConfig c;
    try {
        read_port_config(c, f.string());
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), f.string() + ":4: expected 'key = value', got 'right outA'");
    }
    EXPECT_EQ(c.left.port, "outB");
    spit(f, "floor-light = in9\n");
    try {
        read_port_config(c, f.string());
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), f.string() + ":1: floor-light: 'in9' is not a sensor port (in1..in4)");
    }
    try {
        read_port_config(c, (root / "nope.conf").string());
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("nope.conf: cannot read"), std::string::npos);
    }
}

TEST_F(Ev3Tree, WritesReplaceTheValue) {
    const std::string f = (root / "command").string();
    spit(f, "");
    write_attr(f, "run-direct");
    write_attr(f, "stop");
    EXPECT_EQ(slurp(f), "stop");
    spit(f, " 42\n");
    EXPECT_EQ(read_long(f), 42);
    spit(f, "42x\n");
    try {
        read_long(f);
        FAIL();
    } catch (const SysfsError& e) {
        EXPECT_EQ(std::string(e.what()), f + ": '42x' is not an integer");
    }
    spit(f, "\n");
    EXPECT_THROW(read_long(f), SysfsError);
    EXPECT_THROW(read_attr((root / "gone").string()), SysfsError);
    EXPECT_THROW(write_attr((root / "no/such").string(), "1"), SysfsError);
}

TEST_F(Ev3Tree, FindsDevicesByDriverAndPortNotByNumber) {
    robot();
    const Brick b = find_brick(root.string(), PortConfig{});
    EXPECT_EQ(b.left.dev.name, "motor2");
    EXPECT_EQ(b.right.dev.name, "motor0");
    EXPECT_EQ(b.gripper.dev.name, "motor1");
    EXPECT_EQ(b.floor_light.dev.name, "sensor0");
    EXPECT_EQ(b.gripper_light.dev.name, "sensor3");
    EXPECT_EQ(b.touch.dev.name, "sensor1");
    EXPECT_EQ(b.ultrasonic.dev.name, "sensor2");
    // Swapped wheels by config.
    PortConfig swapped;
    set_port(swapped, "left", "outB");
    set_port(swapped, "right", "ev3-ports:outA");
    const Brick s = find_brick(root.string(), swapped);
    EXPECT_EQ(s.left.dev.name, "motor0");
    EXPECT_EQ(s.right.dev.name, "motor2");
}

TEST_F(Ev3Tree, MissingDeviceNamesThePortAndListsWhatWasFound) {
    robot();
    fs::remove_all(root / "tacho-motor/motor2");
    motor("motor3", "lego-ev3-m-motor", "outA"); // the wrong motor on the left wheel's port
    try {
        find_brick(root.string(), PortConfig{});
        FAIL();
    } catch (const SetupError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find("no lego-ev3-l-motor (left wheel) on port outA; found in " + root.string() + ": "), 0u) << m;
        EXPECT_NE(m.find("tacho-motor/motor3 lego-ev3-m-motor at outA"), std::string::npos) << m;
        EXPECT_NE(m.find("lego-sensor/sensor2 lego-ev3-us at in4"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos);
    }
    fs::remove_all(root / "power_supply");
    try {
        find_brick(root.string(), PortConfig{});
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("; no battery (power_supply/lego-ev3-battery)"), std::string::npos);
    }
}

TEST_F(Ev3Tree, StartSetsModesBrakePolarityAndRunDirect) {
    robot();
    PortConfig c;
    set_port(c, "right-polarity", "inversed");
    Brick b = find_brick(root.string(), c);
    start_brick(b);
    for (const char* m : {"motor0", "motor1", "motor2"}) {
        const fs::path d = root / "tacho-motor" / m;
        EXPECT_EQ(get(d / "command"), "run-direct") << m;
        EXPECT_EQ(get(d / "stop_action"), "brake") << m;
        EXPECT_EQ(get(d / "duty_cycle_sp"), "0") << m;
    }
    EXPECT_EQ(get(root / "tacho-motor/motor0/polarity"), "inversed");
    EXPECT_EQ(get(root / "tacho-motor/motor2/polarity"), "normal");
    EXPECT_EQ(get(root / "lego-sensor/sensor0/mode"), "COL-REFLECT");
    EXPECT_EQ(get(root / "lego-sensor/sensor3/mode"), "COL-REFLECT");
    EXPECT_EQ(get(root / "lego-sensor/sensor2/mode"), "US-DIST-CM");
    EXPECT_EQ(get(root / "lego-sensor/sensor1/mode"), "TOUCH");
    EXPECT_EQ(b.ultrasonic.decimals, 1);
}

TEST_F(Ev3Tree, StartRefusesASensorWithoutItsMode) {
    robot();
    spit(root / "lego-sensor/sensor0/modes", "COL-AMBIENT COL-COLOR\n");
    Brick b = find_brick(root.string(), PortConfig{});
    try {
        start_brick(b);
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("floor light sensor (lego-ev3-color on in3, lego-sensor/sensor0) has no mode COL-REFLECT"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(Ev3Tree, ReadingsAreScaled) {
    robot();
    Brick b = find_brick(root.string(), PortConfig{});
    start_brick(b);
    Readings r = read_brick(b);
    EXPECT_DOUBLE_EQ(r.floor_light, 72);
    EXPECT_DOUBLE_EQ(r.gripper_light, 9);
    EXPECT_DOUBLE_EQ(r.ultrasonic_cm, 123.4); // value0 in mm, decimals 1
    EXPECT_FALSE(r.touch);
    EXPECT_DOUBLE_EQ(r.battery_mv, 7412); // microvolts
    spit(root / "lego-sensor/sensor1/value0", "1\n");
    spit(root / "lego-sensor/sensor2/value0", "2550\n");
    r = read_brick(b);
    EXPECT_TRUE(r.touch);
    EXPECT_DOUBLE_EQ(r.ultrasonic_cm, 255);
}

TEST_F(Ev3Tree, BadOrVanishedSensorIsAFaultNamingIt) {
    robot();
    Brick b = find_brick(root.string(), PortConfig{});
    start_brick(b);
    spit(root / "lego-sensor/sensor0/value0", "150\n");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "floor light sensor (lego-ev3-color on in3, lego-sensor/sensor0): value0 150 is outside 0..100");
    }
    spit(root / "lego-sensor/sensor0/value0", "50\n");
    spit(root / "power_supply/lego-ev3-battery/voltage_now", "lots\n");
    EXPECT_THROW(read_brick(b), HardwareFault);
    fs::remove(root / "power_supply/lego-ev3-battery/voltage_now");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_EQ(std::string(e.what()), "battery (" + (root / "power_supply/lego-ev3-battery").string() + ") vanished");
    }
    spit(root / "power_supply/lego-ev3-battery/voltage_now", "7000000\n");
    fs::remove_all(root / "lego-sensor/sensor1");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "touch sensor (lego-ev3-touch on in1, lego-sensor/sensor1) vanished");
    }
}

TEST_F(Ev3Tree, DriveWritesDutyAndStopStopsEveryMotorThatIsLeft) {
    robot();
    Brick b = find_brick(root.string(), PortConfig{});
    start_brick(b);
    drive_brick(b, {35, -20, 150});
    EXPECT_EQ(get(root / "tacho-motor/motor2/duty_cycle_sp"), "35");
    EXPECT_EQ(get(root / "tacho-motor/motor0/duty_cycle_sp"), "-20");
    EXPECT_EQ(get(root / "tacho-motor/motor1/duty_cycle_sp"), "100"); // clamped
    fs::remove_all(root / "tacho-motor/motor0");
    try {
        drive_brick(b, {35, -20, 0});
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "right wheel (lego-ev3-l-motor on outB, tacho-motor/motor0) vanished");
    }
    // Caught half-way through going, as `rm -rf` in ev3.unplug leaves it: the
    // attribute gone, its folder not yet.
    fs::remove(root / "tacho-motor/motor2/duty_cycle_sp");
    ASSERT_TRUE(fs::is_directory(root / "tacho-motor/motor2"));
    try {
        drive_brick(b, {35, -20, 0});
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "left wheel (lego-ev3-l-motor on outA, tacho-motor/motor2) vanished");
    }
    spit(root / "tacho-motor/motor2/duty_cycle_sp", "");
    const std::vector<std::string> failed = stop_brick(b);
    ASSERT_EQ(failed.size(), 1u);
    EXPECT_EQ(failed[0].find("right wheel (lego-ev3-l-motor on outB"), 0u);
    EXPECT_EQ(get(root / "tacho-motor/motor2/command"), "stop");
    EXPECT_EQ(get(root / "tacho-motor/motor1/command"), "stop");
    EXPECT_EQ(get(root / "tacho-motor/motor2/duty_cycle_sp"), "0");
}

TEST_F(Ev3Tree, EmergencyStopWritesStopToEveryArmedMotor) {
    robot();
    Brick b = find_brick(root.string(), PortConfig{});
    start_brick(b);
    arm_emergency_stop(motor_command_paths(b));
    emergency_stop();
    for (const char* m : {"motor0", "motor1", "motor2"}) EXPECT_EQ(get(root / "tacho-motor" / m / "command"), "stop");
    EXPECT_THROW(arm_emergency_stop({"a", "b", "c", "d"}), std::invalid_argument);
    EXPECT_THROW(arm_emergency_stop({std::string(600, 'x')}), std::invalid_argument);
}

TEST_F(Ev3Tree, TraceIsRenamedWholeOrRemoved) {
    const std::string path = (root / "run.csv").string();
    TraceFile t;
    open_trace(t, path);
    EXPECT_TRUE(fs::exists(path + ".tmp"));
    EXPECT_FALSE(fs::exists(path));
    append_trace(t, {0.5, std::nullopt, Readings{}, Predicates{}, "Search/Wander", {30, 40, 0}});
    finish_trace(t);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    EXPECT_EQ(slurp(path), std::string(trace_csv_header()) + "0.500,,,,75.00,10.00,255.00,0,8000.0,-,Search/Wander,30,40,0\n");
    TraceFile bad;
    try {
        open_trace(bad, (root / "no/such/run.csv").string());
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no/such/run.csv"), std::string::npos);
    }
    TraceFile gone;
    open_trace(gone, path + "2");
    discard_trace(gone);
    EXPECT_FALSE(fs::exists(path + "2.tmp"));
    EXPECT_FALSE(fs::exists(path + "2"));
}

TEST_F(Ev3Tree, ARowThatCannotBeWrittenEndsTheTrace) {
    // Under a file-size limit (SIGXFSZ ignored, as forager-ev3 does) a row fails
    // once the stream flushes: the temporary goes and the trace is no longer
    // active, so the end of the run has nothing left to finish or report.
    const std::string path = (root / "full.csv").string();
    TraceFile t;
    open_trace(t, path);
    rlimit before{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit tiny = before;
    tiny.rlim_cur = 64;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tiny), 0);
    std::string error;
    for (int i = 0; i < 100000 && error.empty(); ++i) {
        try {
            append_trace(t, {0.02 * i, std::nullopt, Readings{}, Predicates{}, "Search/Wander", {30, 40, 0}});
        } catch (const std::runtime_error& e) {
            error = e.what();
        }
    }
    setrlimit(RLIMIT_FSIZE, &before);
    std::signal(SIGXFSZ, previous);
    EXPECT_EQ(error, "cannot write trace '" + path + "': File too large");
    EXPECT_FALSE(t.active());
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    EXPECT_FALSE(fs::exists(path));
}

TEST_F(Ev3Tree, LoopTicksAtItsRateAndTracesEveryTick) {
    robot();
    Brick b = find_brick(root.string(), PortConfig{});
    start_brick(b);
    Controller c(make_chart("fixed"), Params{});
    TraceFile t;
    open_trace(t, (root / "loop.csv").string());
    LoopOptions o;
    o.rate_hz = 50;
    o.speedup = 2;      // 1 s of controller time in 0.5 s
    o.duration_s = 1.0; // ticks due at 0, 0.02, ... 0.98
    LoopStats s;
    EXPECT_EQ(run_loop(b, c, &t, o, s), LoopEnd::duration);
    finish_trace(t);
    // Real time: a loaded machine may skip slots (an overrun), never add ticks.
    EXPECT_LE(s.ticks, 50);
    EXPECT_GE(s.ticks, 10);
    EXPECT_LE(s.overruns, s.ticks);
    EXPECT_GE(s.last_t, 0.9); // ticked up to the end ...
    EXPECT_LT(s.last_t, 1.0); // ... and not past it
    std::ifstream in(root / "loop.csv");
    long lines = 0, early = 0;
    std::string first_early;
    for (std::string l; std::getline(in, l); ++lines) {
        if (lines == 0) continue; // the header
        // Whatever the load: the k-th tick (from 0) never runs before its slot at 0.02 k.
        const double tick_t = std::stod(l.substr(0, l.find(',')));
        if (tick_t < 0.02 * static_cast<double>(lines - 1) - 1e-3 && early++ == 0)
            first_early = "tick " + std::to_string(lines - 1) + " at " + l.substr(0, l.find(','));
    }
    EXPECT_EQ(early, 0) << "ticks before their slot, the first: " << first_early;
    EXPECT_EQ(lines, s.ticks + 1);
    EXPECT_EQ(c.state_path(), "Search/Wander");
    const long left = std::stol(get(root / "tacho-motor/motor2/duty_cycle_sp"));
    EXPECT_GT(left, 0); // wandering forward
}

} // namespace
