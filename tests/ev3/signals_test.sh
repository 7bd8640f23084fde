#!/usr/bin/env bash
# Test 3 (issue 6), signals: SIGTERM or SIGINT mid-run stops every motor
# (command = stop), keeps the trace, reports the ticks and exits 0. A crash
# (SIGSEGV, SIGABRT, as std::terminate raises) stops them from the handler.
source "$(dirname "$0")/common.sh"
fake_sysfs "$captured" "$sys" old

for sig in TERM INT; do
  rm -f "$tmp/run.csv"
  ev3_start --sysfs-root "$sys" --trace "$tmp/run.csv"
  wait_for 20 "both wheels in run-direct" running
  wait_for 10 "both wheels forward" wheels -gt -gt
  all_stopped "$sys" && fail "motors stopped before SIG$sig"
  kill -"$sig" "$pid"
  wait_for 10 "forager-ev3 to exit after SIG$sig" exited
  ev3_wait
  [ "$rc" -eq 0 ] || fail "exit $rc after SIG$sig, want 0"
  all_stopped "$sys" || fail "after SIG$sig a motor's command is '$(cat "$sys"/tacho-motor/*/command | tr '\n' ' ')', want stop"
  grep -q "stopped by SIG$sig; motors stopped" "$tmp/out" || fail "SIG$sig not reported"
  [ -f "$tmp/run.csv" ] && [ ! -e "$tmp/run.csv.tmp" ] || fail "trace not renamed into place after SIG$sig"
  [ "$(wc -l <"$tmp/run.csv")" -gt 1 ] || fail "empty trace after SIG$sig"
  [ ! -s "$tmp/err" ] || fail "stderr after SIG$sig"
  # Ready for the next round: the fake motors as found after boot.
  for m in "$sys"/tacho-motor/*; do : >"$m/command"; done
done
ulimit -c 0 # no core files from the crashes below
# (stderr: bash's own "Segmentation fault" notices; failures go to stdout)
for sig in SEGV ABRT; do
  ev3_start --sysfs-root "$sys"
  wait_for 20 "both wheels in run-direct" running
  kill -"$sig" "$pid"
  wait_for 10 "forager-ev3 to die of SIG$sig" exited
  ev3_wait
  [ "$rc" -gt 128 ] || fail "exit $rc after SIG$sig, want death by the signal"
  all_stopped "$sys" || fail "after SIG$sig a motor's command is '$(cat "$sys"/tacho-motor/*/command | tr '\n' ' ')', want stop"
  grep -q "^forager-ev3: crashed; motors stopped$" "$tmp/err" || fail "no crash message after SIG$sig"
  for m in "$sys"/tacho-motor/*; do : >"$m/command"; done
done 2>/dev/null
echo "ok: SIGTERM, SIGINT, SIGSEGV and SIGABRT stop every motor"
