#!/usr/bin/env bash
# Test 3 (issue 6), signals: SIGTERM, SIGINT or SIGHUP mid-run stops every
# motor (command = stop), keeps the trace, reports the ticks and exits 0. A
# second stop signal, or a crash (SIGSEGV, SIGABRT, as std::terminate raises),
# stops them from the handler itself. A process without these handlers dies of
# the signal (exit 128 + N, which timeout --preserve-status passes on too) and
# leaves the wheels in run-direct: each case below asserts what only the
# handler does (exit 0, or the motors stopped and its message).
source "$(dirname "$0")/common.sh"
fake_sysfs "$captured" "$sys" old

# Ready for the next round: the fake motors as found after boot.
reset_motors() {
  local m
  for m in "$sys"/tacho-motor/*; do : >"$m/command"; done
}
commands() { local m; for m in "$sys"/tacho-motor/*; do printf '%s ' "$(val "$m/command")"; done; }
start_running() { # ARGS...: forager-ev3 driving both wheels forward
  ev3_start --sysfs-root "$sys" "$@"
  wait_for 20 "both wheels in run-direct" running
  wait_for 10 "both wheels forward" wheels -gt -gt
  all_stopped "$sys" && fail "motors stopped before the signal"
}

for sig in TERM INT HUP; do
  rm -f "$tmp/run.csv"
  start_running --trace "$tmp/run.csv"
  kill -"$sig" "$pid"
  wait_for 10 "forager-ev3 to exit after SIG$sig" exited
  ev3_wait
  [ "$rc" -eq 0 ] || fail "exit $rc after SIG$sig, want 0 (without the handler: $((128 + $(kill -l "$sig"))))"
  all_stopped "$sys" || fail "after SIG$sig a motor's command is '$(commands)', want stop"
  grep -q "stopped by SIG$sig; motors stopped" "$tmp/out" || fail "SIG$sig not reported"
  [ -f "$tmp/run.csv" ] && [ ! -e "$tmp/run.csv.tmp" ] || fail "trace not renamed into place after SIG$sig"
  [ "$(wc -l <"$tmp/run.csv")" -gt 1 ] || fail "empty trace after SIG$sig"
  [ ! -s "$tmp/err" ] || fail "stderr after SIG$sig"
  reset_motors
done

# Asked twice before the loop could act on the first (both signals pending
# while the process is stopped): the handler stops the motors and exits
# 128 + N at once (N of whichever qemu delivers second), with no report.
start_running
kill -STOP "$pid"
kill -INT "$pid"
kill -TERM "$pid"
kill -CONT "$pid"
wait_for 10 "forager-ev3 to exit after SIGINT and SIGTERM" exited
ev3_wait
[ "$rc" -eq 130 ] || [ "$rc" -eq 143 ] || fail "exit $rc after a second stop signal, want 130 or 143"
all_stopped "$sys" || fail "after a second stop signal a motor's command is '$(commands)', want stop"
grep -q "stopped by" "$tmp/out" && fail "a second stop signal let the loop finish its report"
reset_motors

ulimit -c 0 # no core files from the crashes below
# (stderr: bash's own "Segmentation fault" notices; failures go to stdout)
for sig in SEGV ABRT; do
  ev3_start --sysfs-root "$sys"
  wait_for 20 "both wheels in run-direct" running
  kill -"$sig" "$pid"
  wait_for 10 "forager-ev3 to die of SIG$sig" exited
  ev3_wait
  # The handler re-raises the signal once the motors are stopped.
  [ "$rc" -eq $((128 + $(kill -l "$sig"))) ] || fail "exit $rc after SIG$sig, want death by the signal"
  all_stopped "$sys" || fail "after SIG$sig a motor's command is '$(commands)', want stop"
  # (qemu adds its own "uncaught target signal" line)
  [ "$(grep -v "^qemu: uncaught target signal" "$tmp/err")" = "forager-ev3: crashed; motors stopped" ] ||
    fail "stderr after SIG$sig: $(cat "$tmp/err")"
  reset_motors
done 2>/dev/null
echo "ok: SIGTERM, SIGINT, SIGHUP, a second stop signal, SIGSEGV and SIGABRT stop every motor"
