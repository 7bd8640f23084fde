#!/usr/bin/env bash
# Test 1 (issue 6): the ARM forager-ev3 under qemu against a fake tree built
# from captured ev3dev nodes. It finds the devices by driver and port (new
# style addresses, N unrelated to the port), sets the sensor modes, brakes,
# drives the wheels forward while wandering, backs off when the bumper is
# pressed, and on a low battery heads home (straight run, the turn onto the
# line, edge following) and stops at the hive. The trace is in the simulator's
# format with no pose; its state column shows each of those states in order.
source "$(dirname "$0")/common.sh"
fake_sysfs "$captured" "$sys" new

# 5x speed: 3 s of backoff take 0.6 s.
ev3_start --sysfs-root "$sys" --chart fixed --speedup 5 --trace "$tmp/run.csv"
wait_for 20 "both wheels in run-direct" running
for s in "$(floor_sensor "$sys")" "$(grip_sensor "$sys")"; do
  [ "$(val "$s/mode")" = COL-REFLECT ] || fail "colour sensor $s is in mode '$(val "$s/mode")', want COL-REFLECT"
done
[ "$(val "$(sonar_sensor "$sys")/mode")" = US-DIST-CM ] || fail "ultrasonic sensor not in US-DIST-CM"
for m in "$sys"/tacho-motor/*; do
  [ "$(val "$m/stop_action")" = brake ] || fail "$m: stop_action '$(val "$m/stop_action")', want brake"
  [ "$(val "$m/polarity")" = normal ] || fail "$m: polarity '$(val "$m/polarity")', want normal"
done
wait_for 10 "both wheels forward (wandering)" wheels -gt -gt

# The bumper: back off while it is pressed, then wander on.
put "$(touch_sensor "$sys")/value0" 1
wait_for 10 "both wheels backwards after a touch" wheels -lt -lt
put "$(touch_sensor "$sys")/value0" 0
wait_for 20 "both wheels forward again after the backoff" wheels -gt -gt

# Battery low: heads home. The floor turns black (the line), then the
# ultrasonic sensor sees the hive at 30 cm: the robot stops for good.
# Each step waits for the motors to show the last one took effect.
duties() {
  l=$(val "$(left_motor "$sys")/duty_cycle_sp")
  r=$(val "$(right_motor "$sys")/duty_cycle_sp")
  [ -n "$l" ] && [ -n "$r" ]
}
straight() { duties && [ "$l" -gt 0 ] && [ "$l" -eq "$r" ]; }
# On black (8) the P-follower steers off the line: 30 + 0.7 (8 - 40) = 8 on
# the left wheel, 52 on the right. Align's turn in place (-30, 30) is not it.
edge_following() { duties && [ "$l" -eq 8 ] && [ "$r" -eq 52 ]; }
put "$(battery "$sys")/voltage_now" 6500000
wait_for 10 "the straight run home (both wheels equal, forward)" straight
put "$(floor_sensor "$sys")/value0" 8
wait_for 10 "edge following on the black line" edge_following
put "$(sonar_sensor "$sys")/value0" 300
stopped_wheels() { wheels -eq -eq; }
wait_for 10 "wheels at 0 at the hive" stopped_wheels
sleep 1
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
head -n 1 "$trace" | grep -qx 't,x,y,heading,floor_light,gripper_light,ultrasonic_cm,touch,battery_mv,predicates,state,left,right,gripper' ||
  fail "trace header: $(head -n 1 "$trace")"
awk -F, 'NR > 1 && ($2 != "" || $3 != "" || $4 != "") { exit 1 }' "$trace" || fail "trace has a pose"
awk -F, 'NR > 1 && $11 == "Search/Wander" && !($12 > 0 && $13 > 0) { exit 1 }' "$trace" ||
  fail "a wandering tick does not drive both wheels forward"
awk -F, 'NR > 1 && $8 == 1 && $11 ~ /AvoidEdges\/(Backoff|Reverse)|AvoidObstacle\/(Backoff|Reverse)/ && $12 < 0 && $13 < 0 { f = 1 } END { exit !f }' "$trace" ||
  fail "no backing-off tick with the touch pressed"
# From the first low reading on: no more searching, the way home in order.
order=$(awk -F, 'NR > 1 && $9 < 7000 { print $11 }' "$trace" | uniq | tr '\n' ' ')
# fixed turns left where the straight run meets the line (Align), then
# follows it; the hive is put in view only once the wheels show the following.
want="BatteryLow/Return/Straight BatteryLow/Return/Align BatteryLow/Return/EdgeFollow BatteryLow/Stopped "
[ "$order" = "$want" ] || fail "after the battery went low the states were: $order; want $want"
awk -F, 'NR > 1 && $11 == "BatteryLow/Return/EdgeFollow" && $5 == 8 && $12 == 8 && $13 == 52 { f = 1 } END { exit !f }' "$trace" ||
  fail "no edge-following tick on the line (floor 8, wheels 8 and 52)"
awk -F, 'NR > 1 && $11 == "BatteryLow/Stopped" && ($12 != 0 || $13 != 0 || $14 != 0) { exit 1 }' "$trace" ||
  fail "a motor runs in BatteryLow/Stopped"
# Stopped to the end (the order above), and for a while: the 1 s of wall time
# waited above is 5 s of controller time at 5x, whatever number of ticks it took.
awk -F, 'NR > 1 && $11 == "BatteryLow/Stopped" { if (first == "") first = $1; last = $1 } END { exit !(first != "" && last - first >= 2) }' "$trace" ||
  fail "the trace shows less than 2 s in BatteryLow/Stopped"
echo "ok: $(($(wc -l <"$trace") - 1)) ticks traced"; cat "$tmp/out"
