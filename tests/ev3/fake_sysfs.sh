# Sourced by the forager-ev3 tests: builds a fake ev3dev /sys/class tree and
# reads and writes it the way the kernel would be read and written.
#
# fake_sysfs CAPTURED DIR STYLE
#   CAPTURED: tests/ev3/captured (real nodes from bricks, copied from ../shared/ev3dev-fake-sys/devices)
#   STYLE: "old" (address outA, as captured) or "new" (ev3-ports:outA, as
#   current ev3dev-stretch kernels write it).
# The numbers N in motorN/sensorN deliberately do not follow the ports.
#
#   tacho-motor/motor0   large motor    outB  (right wheel)
#   tacho-motor/motor1   medium motor   outC  (gripper)
#   tacho-motor/motor2   large motor    outA  (left wheel)
#   lego-sensor/sensor0  colour         in3   (floor light)
#   lego-sensor/sensor1  touch          in1
#   lego-sensor/sensor2  ultrasonic     in4
#   lego-sensor/sensor3  colour         in2   (gripper light)
#   power_supply/lego-ev3-battery
#
# Motors and the touch sensor are the captured nodes (address rewritten).
# No colour sensor, ultrasonic sensor or battery was captured: they are built
# from ev3dev's documentation on the captured sensor node's layout.

# put FILE VALUE: replaces the value whole (rename), as a kernel attribute
# changes, so a concurrent reader never sees a half-written file.
put() {
  printf '%s\n' "$2" >"$1.new" && mv -f "$1.new" "$1"
}

# val FILE: the value (without newline). forager-ev3 writes by truncating and
# writing, so a read in between sees an empty file: read again (a while) until
# there is a value; a file that stays empty reads as empty.
val() {
  local v i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    v=$(cat "$1" 2>/dev/null)
    [ -n "$v" ] && break
  done
  printf '%s' "$v"
}

_address() { # PORT STYLE
  if [ "$2" = new ]; then echo "ev3-ports:$1"; else echo "$1"; fi
}

_motor() { # CAPTURED DIR NODE PORT STYLE
  cp -r "$1/$3" "$2"
  chmod -R u+w "$2"
  local addr
  addr=$(_address "$4" "$5")
  put "$2/address" "$addr"
  put "$2/uevent" "LEGO_DRIVER_NAME=$(cat "$2/driver_name")
LEGO_ADDRESS=$addr"
  # As a motor is found after boot: stopped, coasting.
  : >"$2/command"
  put "$2/duty_cycle_sp" 0
  put "$2/stop_action" coast
  put "$2/state" ""
}

_sensor() { # CAPTURED DIR NODE PORT STYLE
  cp -r "$1/$3" "$2"
  chmod -R u+w "$2"
  local addr
  addr=$(_address "$4" "$5")
  put "$2/address" "$addr"
  put "$2/uevent" "LEGO_DRIVER_NAME=$(cat "$2/driver_name")
LEGO_ADDRESS=$addr"
}

# _lego_sensor CAPTURED DIR PORT STYLE DRIVER MODES MODE UNITS DECIMALS VALUE0
_lego_sensor() {
  _sensor "$1" "$2" infrared_sensor "$3" "$4"
  put "$2/driver_name" "$5"
  put "$2/uevent" "LEGO_DRIVER_NAME=$5
LEGO_ADDRESS=$(cat "$2/address")"
  put "$2/modes" "$6"
  put "$2/mode" "$7"
  put "$2/units" "$8"
  put "$2/decimals" "$9"
  put "$2/num_values" 1
  put "$2/bin_data_format" s16
  put "$2/commands" ""
  put "$2/value0" "${10}"
  local i
  for i in 1 2 3 4 5 6 7; do put "$2/value$i" 0; done
}

fake_sysfs() {
  local cap=$1 root=$2 style=$3
  mkdir -p "$root/tacho-motor" "$root/lego-sensor" "$root/power_supply"
  _motor "$cap" "$root/tacho-motor/motor0" large_motor outB "$style"
  _motor "$cap" "$root/tacho-motor/motor1" medium_motor outC "$style"
  _motor "$cap" "$root/tacho-motor/motor2" large_motor outA "$style"
  _sensor "$cap" "$root/lego-sensor/sensor1" touch_sensor in1 "$style"
  # Colour sensor (lego-ev3-color): REFLECT is 0..100 %, no decimals. Found
  # in COL-COLOR, so that the test sees forager-ev3 switch it.
  local color_modes="COL-REFLECT COL-AMBIENT COL-COLOR REF-RAW RGB-RAW COL-CAL"
  _lego_sensor "$cap" "$root/lego-sensor/sensor0" in3 "$style" lego-ev3-color "$color_modes" COL-COLOR col 0 75
  _lego_sensor "$cap" "$root/lego-sensor/sensor3" in2 "$style" lego-ev3-color "$color_modes" COL-COLOR col 0 10
  # Ultrasonic (lego-ev3-us): US-DIST-CM has decimals 1, value0 in mm (0..2550).
  _lego_sensor "$cap" "$root/lego-sensor/sensor2" in4 "$style" lego-ev3-us \
    "US-DIST-CM US-DIST-IN US-LISTEN US-SI-CM US-SI-IN US-DC-CM US-DC-IN" US-DIST-IN in 1 1800
  # Battery: power_supply class, voltage in microvolts.
  local bat=$root/power_supply/lego-ev3-battery
  mkdir -p "$bat"
  put "$bat/type" Battery
  put "$bat/scope" System
  put "$bat/technology" Unknown
  put "$bat/voltage_max_design" 9000000
  put "$bat/voltage_min_design" 6000000
  put "$bat/current_now" 180000
  put "$bat/voltage_now" 8100000
  put "$bat/uevent" "POWER_SUPPLY_NAME=lego-ev3-battery
POWER_SUPPLY_TYPE=Battery
POWER_SUPPLY_VOLTAGE_NOW=8100000"
}

# Paths of the parts, by role.
left_motor() { echo "$1/tacho-motor/motor2"; }
right_motor() { echo "$1/tacho-motor/motor0"; }
gripper_motor() { echo "$1/tacho-motor/motor1"; }
floor_sensor() { echo "$1/lego-sensor/sensor0"; }
touch_sensor() { echo "$1/lego-sensor/sensor1"; }
sonar_sensor() { echo "$1/lego-sensor/sensor2"; }
grip_sensor() { echo "$1/lego-sensor/sensor3"; }
battery() { echo "$1/power_supply/lego-ev3-battery"; }

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 50 ms until it
# succeeds; fails the test naming WHAT after SECONDS, or at once if the
# program started in the background ($pid) has exited meanwhile.
wait_for() {
  local limit=$1 what=$2
  shift 2
  local end=$((SECONDS + limit))
  while ! "$@"; do
    if [ -n "${pid:-}" ] && ! kill -0 "$pid" 2>/dev/null; then
      fail "forager-ev3 exited while waiting for: $what"
    fi
    if [ $SECONDS -ge $end ]; then
      fail "timed out after ${limit}s waiting for: $what"
    fi
    sleep 0.05
  done
}

# all_stopped ROOT: every motor's command is stop.
all_stopped() {
  local m
  for m in "$1"/tacho-motor/*; do
    [ "$(val "$m/command")" = stop ] || return 1
  done
}
