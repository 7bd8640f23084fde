#!/usr/bin/env bash
# Sim in the loop: the ARM forager-ev3 under qemu drives the simulated robot
# through a fake sysfs tree that the simulator serves (tests/ev3/sim_in_loop.cpp),
# both at 4x real time, until it delivers the object of
# tests/ev3/one-object-near-home.toml.
# Usage: sim_in_loop_test.sh EV3_BUILD_DIR CAPTURED_NODES HOST_BUILD_DIR
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
host=$3
fake_sysfs "$captured" "$sys" new
speedup=4
# The simulator first, so the sensors read the world before the first tick.
"$host/forager_sim_in_loop" "$sys" "$here/one-object-near-home.toml" $speedup 60 >"$tmp/sim" 2>&1 &
sim=$!
ev3_start --sysfs-root "$sys" --speedup $speedup --duration 240 --trace "$tmp/run.csv"
src=0
wait "$sim" || src=$?
kill -TERM "$pid" 2>/dev/null
ev3_wait
cat "$tmp/sim"
[ "$src" -eq 0 ] || fail "the simulated robot delivered nothing (simulator exit $src)"
all_stopped "$sys" || fail "a motor's command is not stop at exit"
grep -q "Grasp" "$tmp/run.csv" && grep -q "Release" "$tmp/run.csv" || fail "the trace shows no grasp and release"
echo "ok: sim in the loop delivered"
