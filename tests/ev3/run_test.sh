#!/usr/bin/env bash
# Test 1 (issue 6), on the robot of issue 23: the ARM forager-ev3 under qemu
# against a fake tree built from captured ev3dev nodes, its numbers N
# shuffled (renumber). It finds every part by driver and address (new style
# addresses; the ultrasonic, gyro and touch sensors behind the sensor mux on
# in4), sets the sensor modes, brakes, drives the wheels forward out of the
# home zone, backs off when the bumper (on the mux) is pressed, and on a low
# battery heads home by path integration: it turns toward the hive it knows
# is behind it until the gyro says it faces it, curves toward it by the
# gyro's sign, stops to sweep where the tachometers say it has arrived,
# follows the line the far floor sensor sees on that sensor, and stops when
# the ultrasonic sees the hive. The trace is in the simulator's
# format with no pose; its state column shows each of those states in order.
source "$(dirname "$0")/common.sh"
fake_sysfs "$captured" "$sys" new
renumber "$sys"

# 2x speed: the way home (Homing, 20 s at most) is 10 s of wall time.
ev3_start --sysfs-root "$sys" --chart fixed --speedup 2 --trace "$tmp/run.csv"
wait_for 20 "both wheels in run-direct" running
for s in "$(floor_sensor "$sys")" "$(far_floor_sensor "$sys")" "$(grip_sensor "$sys")"; do
  [ "$(val "$s/mode")" = COL-REFLECT ] || fail "colour sensor $s is in mode '$(val "$s/mode")', want COL-REFLECT"
done
[ "$(val "$(sonar_sensor "$sys")/mode")" = US-DIST-CM ] || fail "ultrasonic sensor not in US-DIST-CM"
[ "$(val "$(gyro_sensor "$sys")/mode")" = GYRO-ANG ] || fail "gyro sensor not in GYRO-ANG"
[ "$(val "$(touch_sensor "$sys")/mode")" = TOUCH ] || fail "touch sensor not in TOUCH"
for m in "$sys"/tacho-motor/*; do
  [ "$(val "$m/stop_action")" = brake ] || fail "$m: stop_action '$(val "$m/stop_action")', want brake"
  [ "$(val "$m/polarity")" = normal ] || fail "$m: polarity '$(val "$m/polarity")', want normal"
done
wait_for 10 "both wheels forward (out of the home zone)" wheels -gt -gt

# The bumper, behind the mux: back off while it is pressed, then on again.
put "$(touch_sensor "$sys")/value0" 1
wait_for 10 "both wheels backwards after a touch" wheels -lt -lt
put "$(touch_sensor "$sys")/value0" 0
wait_for 20 "both wheels forward again after the backoff" wheels -gt -gt

# Battery low: heads home. Each step waits for the motors to show the last
# one took effect. The tachometers stood still so far: by path integration the
# robot is where it started, the hive 35 cm behind it. (What the steps check
# is each reading's effect, its sign and scale, not the chart's gains.)
duties() {
  l=$(val "$(left_motor "$sys")/duty_cycle_sp")
  r=$(val "$(right_motor "$sys")/duty_cycle_sp")
  [ -n "$l" ] && [ -n "$r" ]
}
turning_left() { duties && [ "$l" -lt 0 ] && [ "$r" -gt 0 ]; }
straight() { duties && [ "$l" -gt 0 ] && [ "$l" -eq "$r" ]; }
curving_left() { duties && [ "$l" -gt 0 ] && [ "$r" -gt "$l" ]; }
put "$(battery "$sys")/voltage_now" 6500000
wait_for 10 "a left turn in place toward the hive behind" turning_left
# The gyro (GYRO-ANG, clockwise positive) reads half a turn counter-clockwise:
# the hive is dead ahead.
put "$(gyro_sensor "$sys")/value0" -180
wait_for 10 "straight for the hive once the gyro reads -180" straight
# 150 degrees counter-clockwise: the hive 30 degrees to the left, and homing
# curves left. The gyro's sign taken wrong would curve right.
put "$(gyro_sensor "$sys")/value0" -150
wait_for 10 "a curve left for the hive once the gyro reads -150" curving_left
put "$(gyro_sensor "$sys")/value0" -180
wait_for 10 "straight again at -180" straight
# The tachometers: 400 degrees (19.5 cm on 5.6 cm wheels) leave 15.5 cm to
# go; 560 (27.4 cm) leave 7.6, under the 15 cm where homing arrives and turns
# in place to sweep the ultrasonic. Counts taken for double the distance would
# arrive at 400 already, half the distance or backwards not at 560.
for m in "$(left_motor "$sys")" "$(right_motor "$sys")"; do put "$m/position" 400; done
sleep 0.3
straight || fail "wheels $l, $r after 400 tacho degrees; want still straight (15.5 cm to go)"
for m in "$(left_motor "$sys")" "$(right_motor "$sys")"; do put "$m/position" 560; done
wait_for 10 "the sweep in place where the tachometers put the hive" turning_left
# The line under the far floor sensor: follow it on that sensor. On black
# (8) the follower steers left, off the line, both wheels forward.
put "$(far_floor_sensor "$sys")/value0" 8
wait_for 10 "edge following on the far floor sensor" curving_left
# The ultrasonic sees the hive at 30 cm: the robot stops for good.
put "$(sonar_sensor "$sys")/value0" 300
stopped_wheels() { wheels -eq -eq; }
wait_for 10 "wheels at 0 at the hive" stopped_wheels
sleep 1.5
stopped_wheels || fail "wheels moved again after stopping at the hive"
kill -TERM "$pid"
ev3_wait
[ "$rc" -eq 0 ] || fail "exit $rc after SIGTERM, want 0"
all_stopped "$sys" || fail "a motor's command is not stop at exit"
grep -q "stopped by SIGTERM" "$tmp/out" || fail "no 'stopped by SIGTERM' report"
grep -Eq "[0-9]+ ticks in .* [0-9]+ overruns" "$tmp/out" || fail "no tick/overrun report"

# The trace: the simulator's header, no pose, and the states in order.
trace=$tmp/run.csv
[ -f "$trace" ] || fail "no trace written"
[ ! -e "$trace.tmp" ] || fail "trace left as .tmp"
head -n 1 "$trace" | grep -qx 't,x,y,heading,floor_light,gripper_light,ultrasonic_cm,touch,battery_mv,predicates,state,left,right,gripper,monitors' ||
  fail "trace header: $(head -n 1 "$trace")"
awk -F, 'NR > 1 && ($2 != "" || $3 != "" || $4 != "") { exit 1 }' "$trace" || fail "trace has a pose"
awk -F, 'NR > 1 && $11 ~ /^Search\/(Wander|Outward)$/ && !($12 > 0 && $13 > 0) { exit 1 }' "$trace" ||
  fail "a searching tick does not drive both wheels forward"
awk -F, 'NR > 1 && $8 == 1 && $11 ~ /AvoidEdges\/(Backoff|Reverse)|AvoidObstacle\/(Backoff|Reverse)/ && $12 < 0 && $13 < 0 { f = 1 } END { exit !f }' "$trace" ||
  fail "no backing-off tick with the touch pressed"
# Each colour sensor read from its own port: the floor (in3) 75, the gripper (in2) 10.
awk -F, 'NR > 1 && ($5 != 75 || $6 != 10) { exit 1 }' "$trace" ||
  fail "a tick read another floor or gripper light than in3's 75 and in2's 10"
# From the first low reading on: no more searching, the way home in order.
order=$(awk -F, 'NR > 1 && $9 < 7000 { print $11 }' "$trace" | uniq | tr '\n' ' ')
# (the turn onto the line, Align, as the chart has it or not)
[[ "$order" =~ ^"BatteryLow/Return/Homing "("BatteryLow/Return/Align ")?"BatteryLow/Return/FarFollow BatteryLow/Stopped "$ ]] ||
  fail "after the battery went low the states were: $order; want BatteryLow/Return/Homing, [Align,] FarFollow, BatteryLow/Stopped"
awk -F, 'NR > 1 && $11 == "BatteryLow/Return/FarFollow" && $12 > 0 && $13 > $12 { f = 1 } END { exit !f }' "$trace" ||
  fail "no edge-following tick on the far floor sensor (both wheels forward, steering left)"
awk -F, 'NR > 1 && $11 == "BatteryLow/Stopped" && ($12 != 0 || $13 != 0 || $14 != 0) { exit 1 }' "$trace" ||
  fail "a motor runs in BatteryLow/Stopped"
# Stopped to the end (the order above), and for a while: the 1.5 s of wall
# time waited above is 3 s of controller time at 2x, whatever number of ticks it took.
awk -F, 'NR > 1 && $11 == "BatteryLow/Stopped" { if (first == "") first = $1; last = $1 } END { exit !(first != "" && last - first >= 2) }' "$trace" ||
  fail "the trace shows less than 2 s in BatteryLow/Stopped"
echo "ok: $(($(wc -l <"$trace") - 1)) ticks traced"; cat "$tmp/out"
