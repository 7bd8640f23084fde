#!/usr/bin/env bash
# Test 3 (issue 6), a device removed mid-run (its sysfs folder goes, as when
# a cable is pulled): the motors left are stopped, one message names the
# device and its port, exit 3. Once for a sensor, once for a wheel motor.
source "$(dirname "$0")/common.sh"

unplug() { # WHAT DIR WANT_IN_MESSAGE
  rm -rf "$sys"
  fake_sysfs "$captured" "$sys" new
  ev3_start --sysfs-root "$sys" --trace "$tmp/run.csv"
  wait_for 20 "both wheels in run-direct" running
  wait_for 10 "both wheels forward" wheels -gt -gt
  # At once, as the kernel drops a sysfs folder: `rm -rf` takes its files one
  # by one, and forager-ev3 could stop a wheel through a command file not yet
  # removed (it then does not report the wheel as unstoppable).
  rm -rf "$tmp/unplugged"
  mv "$2" "$tmp/unplugged"
  wait_for 10 "forager-ev3 to exit after the $1 was removed" exited
  ev3_wait
  [ "$rc" -eq 3 ] || fail "exit $rc after the $1 was removed, want 3"
  all_stopped "$sys" || fail "a motor left running after the $1 was removed"
  grep -q "^forager-ev3: error: $3 vanished; motors stopped$" "$tmp/err" ||
    fail "message for the removed $1: $(cat "$tmp/err")"
  [ -f "$tmp/run.csv" ] || fail "the trace up to the fault was not kept"
}

unplug "touch sensor" "$sys/lego-sensor/sensor1" 'touch sensor (lego-ev3-touch on in1, lego-sensor/sensor1)'
unplug "right wheel" "$sys/tacho-motor/motor0" 'right wheel (lego-ev3-l-motor on outB, tacho-motor/motor0)'
# The right wheel's folder is gone, so it cannot be told to stop: said so.
grep -q "could not stop right wheel" "$tmp/err" || fail "the unstoppable right wheel is not reported"
echo "ok: removed devices stop the run with exit 3"
