// forager-ev3's hardware layer on the host, against small fake sysfs trees
// (fake_tree.hpp): ports and config, attribute I/O, discovery by driver and
// address, set-up, readings, motor writes, stopping, the trace file and the
// run loop. The sensor mux's configuring is mux_attach_test.cpp's.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <string>
#include <utility>
#include <vector>

#include "ev3/brick.hpp"
#include "ev3/port_config.hpp"
#include "ev3/ports.hpp"
#include "ev3/run_loop.hpp"
#include "ev3/safety.hpp"
#include "ev3/sysfs.hpp"
#include "ev3/trace_file.hpp"
#include "statecharts/charts.hpp"
#include "fake_tree.hpp"

using namespace forager;
using namespace forager::ev3;
using namespace forager::ev3::testing;

namespace {

// The robot found and its mux's sensors attached (the tree's channels need no configuring).
Brick found(const fs::path& root, const PortConfig& c = PortConfig{}) {
    Brick b = find_brick(root.string(), c);
    attach_mux(b, 0.2);
    return b;
}

TEST(Ev3Ports, BothAddressFormsNameThePort) {
    EXPECT_EQ(port_name("outA"), "outA");
    EXPECT_EQ(port_name("ev3-ports:outA"), "outA");
    EXPECT_EQ(port_name("ev3-ports:in4"), "in4");
    EXPECT_EQ(port_name("ev3-ports:in1:i2c1"), "in1:i2c1"); // an NXT I2C sensor is not an EV3 one
    EXPECT_EQ(port_name("ev3-ports:in4:i2c81:mux2"), "in4:i2c81:mux2");
    EXPECT_TRUE(is_motor_port("outD"));
    EXPECT_FALSE(is_motor_port("outE"));
    EXPECT_FALSE(is_motor_port("in1"));
    EXPECT_TRUE(is_sensor_port("in4"));
    EXPECT_FALSE(is_sensor_port("in5"));
    EXPECT_FALSE(is_sensor_port("outA"));
    EXPECT_FALSE(is_sensor_port("mux1"));
}

TEST(Ev3Ports, MuxChannelAddressesAreTheI2cAddressInDecimal) {
    // 0x50, 0x51, 0x52 printed "%d" by nxt_i2c_sensor_core.c; ":muxK" by ms_ev3_smux.c.
    EXPECT_EQ(mux_device_address("in4", 1), "in4:i2c80");
    EXPECT_EQ(mux_device_address("in1", 3), "in1:i2c82");
    EXPECT_EQ(mux_channel_address("in4", 1), "in4:i2c80:mux1");
    EXPECT_EQ(mux_channel_address("in4", 2), "in4:i2c81:mux2");
    EXPECT_EQ(mux_channel_address("in2", 3), "in2:i2c82:mux3");
    EXPECT_TRUE(is_mux_channel("mux1"));
    EXPECT_TRUE(is_mux_channel("mux3"));
    EXPECT_FALSE(is_mux_channel("mux0"));
    EXPECT_FALSE(is_mux_channel("mux4"));
    EXPECT_FALSE(is_mux_channel("in1"));
    EXPECT_EQ(mux_channel("mux2"), 2);
}

TEST(Ev3PortConfig, DefaultsAreTheRobotOfIssue23) {
    const PortConfig d;
    // The three colour sensors direct (fast), the mux on the ultrasonic's old
    // port in4 with the ultrasonic, the gyro and the touch sensor.
    EXPECT_EQ(d.far_floor_light, "in1");
    EXPECT_EQ(d.gripper_light, "in2");
    EXPECT_EQ(d.floor_light, "in3");
    EXPECT_EQ(d.mux, "in4");
    EXPECT_EQ(d.ultrasonic, "mux1");
    EXPECT_EQ(d.gyro, "mux2");
    EXPECT_EQ(d.touch, "mux3");
    EXPECT_EQ(get_port(d, "gyro-scale-cw"), "1");
    EXPECT_NO_THROW(check_ports(d));
}

void expect_refused(PortConfig& c, const char* key, const char* value, const std::string& want) {
    try {
        set_port(c, key, value);
        ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), want);
    }
}

void expect_clash(const PortConfig& c, const std::string& want) {
    try {
        check_ports(c);
        ADD_FAILURE() << "no clash found";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), want);
    }
}

TEST(Ev3PortConfig, KeysSetAndRefuseByName) {
    PortConfig c;
    set_port(c, "left", "ev3-ports:outD");
    set_port(c, "gripper-polarity", "inversed");
    set_port(c, "ultrasonic", "in1");
    EXPECT_EQ(c.left.port, "outD");
    EXPECT_EQ(c.gripper.polarity, Polarity::inversed);
    EXPECT_EQ(get_port(c, "ultrasonic"), "in1");
    expect_refused(c, "left", "in2", "left: 'in2' is not a motor port (outA..outD)");
    EXPECT_THROW(set_port(c, "touch", "outA"), std::invalid_argument);
    EXPECT_THROW(set_port(c, "right-polarity", "reversed"), std::invalid_argument);
    expect_refused(c, "gyro", "mux4", "gyro: 'mux4' is not a sensor port (in1..in4) or mux channel (mux1..mux3)");
    expect_refused(c, "mux", "mux1", "mux: 'mux1' is not a sensor port (in1..in4)");
    try {
        set_port(c, "lefty", "outA");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("unknown key 'lefty'"), std::string::npos);
    }
    // ultrasonic and the far floor sensor both on in1 now
    expect_clash(c, "port in1 is given to both ultrasonic and far-floor-light");
    PortConfig m;
    set_port(m, "gyro", "mux1");
    expect_clash(m, "mux channel mux1 is given to both ultrasonic and gyro");
    PortConfig on_mux;
    set_port(on_mux, "floor-light", "ev3-ports:in4");
    expect_clash(on_mux, "port in4 is given to both floor-light and mux");
    EXPECT_NO_THROW(check_ports(PortConfig{}));
}

TEST(Ev3PortConfig, GyroScalesAreNumbersNearOne) {
    PortConfig c;
    set_port(c, "gyro-scale-cw", "1.013");
    set_port(c, "gyro-scale-ccw", "0.987");
    EXPECT_DOUBLE_EQ(c.gyro_scale_cw, 1.013);
    EXPECT_DOUBLE_EQ(c.gyro_scale_ccw, 0.987);
    EXPECT_EQ(get_port(c, "gyro-scale-ccw"), "0.987");
    for (const char* bad : {"nan", "inf", "0", "-1", "2.5", "1.0x", ""})
        expect_refused(c, "gyro-scale-cw", bad,
                       std::string("gyro-scale-cw: '") + bad + "' is not a number in [0.5, 2]");
    EXPECT_DOUBLE_EQ(c.gyro_scale_cw, 1.013);
}

TEST(Ev3PortConfig, ShippedExampleIsTheDefaults) {
    PortConfig c;
    set_port(c, "left", "outD"); // the file must set it back
    set_port(c, "gyro-scale-cw", "1.5");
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
        EXPECT_EQ(std::string(e.what()),
                  f.string() + ":1: floor-light: 'in9' is not a sensor port (in1..in4) or mux channel (mux1..mux3)");
    }
    spit(f, "gyro = mux2\ngyro-scale-ccw = 3\n");
    try {
        read_port_config(c, f.string());
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), f.string() + ":2: gyro-scale-ccw: '3' is not a number in [0.5, 2]");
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
    const Brick b = found(root);
    EXPECT_EQ(b.left.dev.name, "motor2");
    EXPECT_EQ(b.right.dev.name, "motor0");
    EXPECT_EQ(b.gripper.dev.name, "motor1");
    EXPECT_EQ(b.floor_light.dev.name, "sensor0");
    EXPECT_EQ(b.far_floor_light.dev.name, "sensor1");
    EXPECT_EQ(b.gripper_light.dev.name, "sensor3");
    EXPECT_EQ(b.touch.dev.name, "sensor6");
    EXPECT_EQ(b.gyro.dev.name, "sensor7");
    EXPECT_EQ(b.ultrasonic.dev.name, "sensor8");
    EXPECT_EQ(b.ultrasonic.mux_port.name, "port10");
    EXPECT_EQ(b.ultrasonic.address, "in4:i2c80:mux1");
    EXPECT_TRUE(b.floor_light.mux_port.dir.empty());
    // Swapped wheels by config.
    PortConfig swapped;
    set_port(swapped, "left", "outB");
    set_port(swapped, "right", "ev3-ports:outA");
    const Brick s = found(root, swapped);
    EXPECT_EQ(s.left.dev.name, "motor0");
    EXPECT_EQ(s.right.dev.name, "motor2");
}

// Renames every device of the class by `perm` (new N of the i-th, in name order).
void renumber(const fs::path& dir, const char* prefix, const std::vector<int>& perm) {
    std::vector<fs::path> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path());
    std::sort(names.begin(), names.end());
    ASSERT_EQ(names.size(), perm.size()) << dir;
    for (std::size_t i = 0; i < names.size(); ++i) fs::rename(names[i], dir / ("tmp" + std::to_string(i)));
    for (std::size_t i = 0; i < names.size(); ++i)
        fs::rename(dir / ("tmp" + std::to_string(i)), dir / (prefix + std::to_string(perm[i])));
}

TEST_F(Ev3Tree, ShuffledNumbersStillFindEachPartAndItsReading) {
    robot();
    // Each reading its own value, so a part found in the wrong place shows.
    for (const auto& [addr, value] : std::vector<std::pair<std::string, std::string>>{
             {"ev3-ports:in3", "31"}, {"in1", "41"}, {"in2", "51"}}) {
        for (const auto& e : fs::directory_iterator(root / "lego-sensor"))
            if (get(e.path() / "address") == addr) spit(e.path() / "value0", value + "\n");
    }
    spit(root / "tacho-motor/motor2/position", "100\n");
    struct Shuffle {
        std::vector<int> sensors, ports, motors;
    };
    for (const Shuffle& sh : {Shuffle{{8, 3, 0, 6, 1, 7, 4, 2, 5}, {8, 6, 2, 7}, {2, 0, 1}},
                              Shuffle{{2, 0, 7, 1, 8, 5, 3, 6, 4}, {2, 1, 6, 5}, {1, 2, 0}}}) {
        renumber(root / "lego-sensor", "sensor", sh.sensors);
        renumber(root / "lego-port", "port", sh.ports);
        renumber(root / "tacho-motor", "motor", sh.motors);
        Brick b = found(root);
        start_brick(b);
        spit(b.left.position_path, "460\n"); // the left wheel 360 degrees forward
        const Readings r = read_brick(b);
        EXPECT_DOUBLE_EQ(r.floor_light, 31);
        EXPECT_DOUBLE_EQ(r.far_floor_light, 41);
        EXPECT_DOUBLE_EQ(r.gripper_light, 51);
        EXPECT_DOUBLE_EQ(r.ultrasonic_cm, 123.4);
        EXPECT_DOUBLE_EQ(r.gyro_deg, -45);
        EXPECT_FALSE(r.touch);
        EXPECT_DOUBLE_EQ(r.left_deg, 360);
        EXPECT_DOUBLE_EQ(r.right_deg, 0);
        EXPECT_EQ(get(fs::path(b.ultrasonic.dev.dir) / "driver_name"), "lego-ev3-us");
        EXPECT_EQ(get(fs::path(b.ultrasonic.mux_port.dir) / "address"), "in4:i2c80:mux1");
        EXPECT_EQ(get(fs::path(b.left.dev.dir) / "address"), "outA");
        spit(b.left.position_path, "100\n");
    }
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
        EXPECT_NE(m.find("lego-sensor/sensor8 lego-ev3-us at in4:i2c80:mux1"), std::string::npos) << m;
        EXPECT_NE(m.find("lego-port/port10 ms-ev3-smux-port at in4:i2c80:mux1"), std::string::npos) << m;
        EXPECT_EQ(m.find("ev3-input-port"), std::string::npos) << m; // the brick's own ports say nothing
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

TEST_F(Ev3Tree, AMissingMuxOrChannelIsNamedWithItsAddress) {
    robot();
    // The old robot's wiring: the ultrasonic sensor direct on in4, no mux, no far floor sensor.
    for (const char* n : {"sensor1", "sensor2", "sensor4", "sensor5", "sensor6", "sensor7", "sensor8"})
        fs::remove_all(root / "lego-sensor" / n);
    for (const char* n : {"port8", "port9", "port10"}) fs::remove_all(root / "lego-port" / n);
    sensor("sensor9", "lego-ev3-us", "in4", "US-DIST-CM US-DIST-IN", "1800", 1);
    try {
        find_brick(root.string(), PortConfig{});
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_EQ(std::string(e.what()).find(
                      "no ms-ev3-smux (EV3SensorMux channel 3, for the touch sensor) at in4:i2c82; "
                      "no ms-ev3-smux (EV3SensorMux channel 1, for the ultrasonic sensor) at in4:i2c80; "
                      "no lego-ev3-color (far floor light sensor) on port in1; "
                      "no ms-ev3-smux (EV3SensorMux channel 2, for the gyro sensor) at in4:i2c81; found in "),
                  0u)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("lego-sensor/sensor9 lego-ev3-us at in4"), std::string::npos) << e.what();
    }
    // The mux there, a channel's port not (its I2C device's probe failed).
    fs::remove_all(root);
    robot();
    fs::remove_all(root / "lego-port/port8");
    try {
        find_brick(root.string(), PortConfig{});
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_EQ(std::string(e.what()).find(
                      "no ms-ev3-smux-port (EV3SensorMux channel 2, for the gyro sensor) at in4:i2c81:mux2; found in "),
                  0u)
            << e.what();
    }
}

TEST_F(Ev3Tree, StartSetsModesBrakePolarityAndRunDirect) {
    robot();
    PortConfig c;
    set_port(c, "right-polarity", "inversed");
    Brick b = found(root, c);
    start_brick(b);
    for (const char* m : {"motor0", "motor1", "motor2"}) {
        const fs::path d = root / "tacho-motor" / m;
        EXPECT_EQ(get(d / "command"), "run-direct") << m;
        EXPECT_EQ(get(d / "stop_action"), "brake") << m;
        EXPECT_EQ(get(d / "duty_cycle_sp"), "0") << m;
    }
    EXPECT_EQ(get(root / "tacho-motor/motor0/polarity"), "inversed");
    EXPECT_EQ(get(root / "tacho-motor/motor2/polarity"), "normal");
    for (const char* colour : {"sensor0", "sensor1", "sensor3"})
        EXPECT_EQ(get(root / "lego-sensor" / colour / "mode"), "COL-REFLECT") << colour;
    EXPECT_EQ(get(root / "lego-sensor/sensor8/mode"), "US-DIST-CM");
    EXPECT_EQ(get(root / "lego-sensor/sensor7/mode"), "GYRO-ANG");
    EXPECT_EQ(get(root / "lego-sensor/sensor6/mode"), "TOUCH");
    EXPECT_EQ(b.ultrasonic.decimals, 1);
    EXPECT_EQ(b.gyro.decimals, 0);
}

TEST_F(Ev3Tree, StartRefusesASensorWithoutItsMode) {
    robot();
    spit(root / "lego-sensor/sensor0/modes", "COL-AMBIENT COL-COLOR\n");
    Brick b = found(root);
    try {
        start_brick(b);
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("floor light sensor (lego-ev3-color on in3, lego-sensor/sensor0) has no mode COL-REFLECT"),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(root);
    robot();
    spit(root / "lego-sensor/sensor7/modes", "GYRO-RATE GYRO-FAS\n");
    Brick g = found(root);
    try {
        start_brick(g);
        FAIL();
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("gyro sensor (lego-ev3-gyro on in4:i2c81:mux2, lego-sensor/sensor7) has no mode GYRO-ANG"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(Ev3Tree, ReadingsAreScaled) {
    robot();
    Brick b = found(root);
    start_brick(b);
    Readings r = read_brick(b);
    EXPECT_DOUBLE_EQ(r.floor_light, 72);
    EXPECT_DOUBLE_EQ(r.far_floor_light, 64);
    EXPECT_DOUBLE_EQ(r.gripper_light, 9);
    EXPECT_DOUBLE_EQ(r.ultrasonic_cm, 123.4); // value0 in mm, decimals 1
    EXPECT_FALSE(r.touch);
    EXPECT_DOUBLE_EQ(r.gyro_deg, -45); // counter-clockwise, as GYRO-ANG reports it
    EXPECT_DOUBLE_EQ(r.left_deg, 0);
    EXPECT_DOUBLE_EQ(r.right_deg, 0);
    EXPECT_DOUBLE_EQ(r.battery_mv, 7412); // microvolts
    spit(root / "lego-sensor/sensor6/value0", "1\n");
    spit(root / "lego-sensor/sensor8/value0", "2550\n");
    spit(root / "lego-sensor/sensor7/value0", "3601\n");
    r = read_brick(b);
    EXPECT_TRUE(r.touch);
    EXPECT_DOUBLE_EQ(r.ultrasonic_cm, 255);
    EXPECT_DOUBLE_EQ(r.gyro_deg, 3601); // ten turns clockwise and a degree: no wrapping, no sign change
}

TEST_F(Ev3Tree, TachometersCountForwardFromTheirStart) {
    robot();
    // Left where an earlier run left them; the right wheel inversed as mounted.
    spit(root / "tacho-motor/motor2/position", "-5000\n");
    spit(root / "tacho-motor/motor0/position", "2147483000\n");
    PortConfig c;
    set_port(c, "right-polarity", "inversed");
    Brick b = found(root, c);
    start_brick(b);
    Readings r = read_brick(b);
    EXPECT_DOUBLE_EQ(r.left_deg, 0);
    EXPECT_DOUBLE_EQ(r.right_deg, 0);
    // Both wheels a turn forward. ev3dev already reports an inversed motor's
    // `position` turned round (tacho_motor_class.c), so it counts up too: no sign applied here.
    spit(root / "tacho-motor/motor2/position", "-4640\n");
    spit(root / "tacho-motor/motor0/position", "2147483360\n");
    r = read_brick(b);
    EXPECT_DOUBLE_EQ(r.left_deg, 360);
    EXPECT_DOUBLE_EQ(r.right_deg, 360);
    spit(root / "tacho-motor/motor2/position", "-5090\n"); // a quarter turn back
    EXPECT_DOUBLE_EQ(read_brick(b).left_deg, -90);
    // A motor of another count per turn: degrees all the same.
    fs::remove_all(root);
    robot();
    spit(root / "tacho-motor/motor2/count_per_rot", "720\n");
    Brick fine = found(root);
    start_brick(fine);
    spit(root / "tacho-motor/motor2/position", "720\n");
    EXPECT_DOUBLE_EQ(read_brick(fine).left_deg, 360);
}

TEST_F(Ev3Tree, BadOrVanishedSensorIsAFaultNamingIt) {
    robot();
    Brick b = found(root);
    start_brick(b);
    spit(root / "lego-sensor/sensor0/value0", "150\n");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "floor light sensor (lego-ev3-color on in3, lego-sensor/sensor0): value0 150 is outside 0..100");
    }
    spit(root / "lego-sensor/sensor0/value0", "50\n");
    spit(root / "lego-sensor/sensor7/value0", "40000\n");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "gyro sensor (lego-ev3-gyro on in4:i2c81:mux2, lego-sensor/sensor7): value0 40000 is outside -32768..32767");
    }
    spit(root / "lego-sensor/sensor7/value0", "0\n");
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
    fs::remove_all(root / "lego-sensor/sensor6");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "touch sensor (lego-ev3-touch on in4:i2c82:mux3, lego-sensor/sensor6) vanished");
    }
    spit(root / "lego-sensor/sensor6/value0", "0\n");
    fs::remove(root / "tacho-motor/motor2/position");
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "left wheel (lego-ev3-l-motor on outA, tacho-motor/motor2) vanished");
    }
}

TEST_F(Ev3Tree, UnpluggedMuxNamesItsFirstSensor) {
    robot();
    Brick b = found(root);
    start_brick(b);
    // The mux's cable pulled: its three devices, their ports and the sensors behind them go at once.
    for (const char* n : {"sensor2", "sensor4", "sensor5", "sensor6", "sensor7", "sensor8"})
        fs::remove_all(root / "lego-sensor" / n);
    for (const char* n : {"port8", "port9", "port10"}) fs::remove_all(root / "lego-port" / n);
    try {
        read_brick(b);
        FAIL();
    } catch (const HardwareFault& e) {
        EXPECT_STREQ(e.what(), "ultrasonic sensor (lego-ev3-us on in4:i2c80:mux1, lego-sensor/sensor8) vanished");
    }
}

TEST_F(Ev3Tree, DriveWritesDutyAndStopStopsEveryMotorThatIsLeft) {
    robot();
    Brick b = found(root);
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
    Brick b = found(root);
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
    append_trace(t, {0.5, std::nullopt, Readings{}, Predicates{}, "Search/Wander", {30, 40, 0}, ""});
    finish_trace(t);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    EXPECT_EQ(slurp(path), std::string(trace_csv_header()) + "0.500,,,,75.00,10.00,255.00,0,8000.0,-,Search/Wander,30,40,0,\n");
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
            append_trace(t, {0.02 * i, std::nullopt, Readings{}, Predicates{}, "Search/Wander", {30, 40, 0}, ""});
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
    Brick b = found(root);
    start_brick(b);
    Controller c(make_chart("fixed"), Params{});
    TraceFile t;
    open_trace(t, (root / "loop.csv").string());
    LoopOptions o;
    o.rate_hz = 50;
    o.speedup = 2;      // 1 s of controller time in 0.5 s
    o.duration_s = 1.0; // ticks due at 0, 0.02, ... 0.98
    LoopStats s;
    EXPECT_EQ(run_loop(b, c, nullptr, &t, o, s), LoopEnd::duration);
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
    // The robot starts at home (docs/ev3.md), and the tachometers stand still:
    // it heads out of the home zone, both wheels forward.
    EXPECT_EQ(c.state_path(), "Search/Outward");
    const long left = std::stol(get(root / "tacho-motor/motor2/duty_cycle_sp"));
    EXPECT_GT(left, 0);
}

} // namespace
