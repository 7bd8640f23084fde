#!/usr/bin/env bash
# A device missing at start: one line naming the part, its driver and port,
# and listing every device found; exit 2; nothing written to any motor.
source "$(dirname "$0")/common.sh"
fake_sysfs "$captured" "$sys" old
# The infrared sensor where the ultrasonic one should be.
rm -rf "$(sonar_sensor "$sys")"
_sensor "$captured" "$sys/lego-sensor/sensor7" infrared_sensor in4 old

ev3 --sysfs-root "$sys" --trace "$tmp/run.csv"
[ "$rc" -eq 2 ] || fail "exit $rc, want 2"
[ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "stderr is not one line"
grep -q "^forager-ev3: error: no lego-ev3-us (ultrasonic sensor) on port in4; found in $sys: " "$tmp/err" ||
  fail "message does not name the missing part and port: $(cat "$tmp/err")"
for found in "tacho-motor/motor0 lego-ev3-l-motor at outB" "lego-sensor/sensor7 lego-ev3-ir at in4" \
  "lego-sensor/sensor1 lego-ev3-touch at in1"; do
  grep -qF "$found" "$tmp/err" || fail "found device '$found' not listed: $(cat "$tmp/err")"
done
for m in "$sys"/tacho-motor/*; do
  [ ! -s "$m/command" ] || fail "$m/command was written"
  [ "$(val "$m/stop_action")" = coast ] || fail "$m/stop_action was written"
done
[ ! -e "$tmp/run.csv" ] && [ ! -e "$tmp/run.csv.tmp" ] || fail "a trace was left behind"

# Two missing, and ports given as flags in both forms: every missing part named.
ev3 --sysfs-root "$sys" --gripper ev3-ports:outD --touch in2 --gripper-light in1
[ "$rc" -eq 2 ] || fail "exit $rc, want 2"
grep -q "no lego-ev3-m-motor (gripper) on port outD; no lego-ev3-touch (touch sensor) on port in2; no lego-ev3-color (gripper light sensor) on port in1; no lego-ev3-us" "$tmp/err" ||
  fail "several missing: $(cat "$tmp/err")"
# No tree at all.
ev3 --sysfs-root "$tmp/nothing"
[ "$rc" -eq 2 ] && grep -q "found in $tmp/nothing: nothing$" "$tmp/err" || fail "empty root: $rc $(cat "$tmp/err")"
echo "ok: missing devices are named, exit 2"
