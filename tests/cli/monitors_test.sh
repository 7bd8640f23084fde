#!/usr/bin/env bash
# forager monitors: the run-time monitors of a chart (docs/assurance.md), as
# spec::Monitors makes them: the five invariants, the requirements that apply
# to the chart (none to the fallback safe-stop), the ten watched assumptions
# with their bounds; an unknown chart is refused.
#   monitors_test.sh FORAGER
set -u
forager=$1
fail() { echo "FAIL: $*"; exit 1; }
out=$("$forager" monitors --chart fixed) || fail "forager monitors --chart fixed exited $?"
count() { grep -c "^  $1  " <<<"$out"; }
[ "$(count invariant)" -eq 5 ] || fail "$(count invariant) invariants, want 5"
[ "$(count assumption)" -eq 10 ] || fail "$(count assumption) assumptions, want 10 (every one but sensors-free)"
grep -q '^  assumption  sensors-free' <<<"$out" && fail "sensors-free has a monitor"
grep -q '^  assumption  fair-return: .*(120.00 s)' <<<"$out" || fail "fair-return without its 120 s bound"
grep -q '^  assumption  fair-timers: .*(0.02 s)' <<<"$out" || fail "fair-timers without its one tick"
reqs=$(count requirement)
[ "$reqs" -ge 40 ] || fail "only $reqs requirements on fixed"
paper=$("$forager" monitors --chart paper | grep -c '^  requirement  ')
[ "$paper" -lt "$reqs" ] || fail "paper has $paper requirements, fixed $reqs: some are not for paper"
"$forager" monitors --chart paper | grep -q '^  requirement  fixed.rest-exits-home' && fail "fixed.rest-exits-home is not for paper"
stop=$("$forager" monitors --chart safe-stop)
[ "$(grep -c '^  requirement  ' <<<"$stop")" -eq 0 ] || fail "the fallback has requirement monitors"
err=$("$forager" monitors --chart nope 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "an unknown chart exited $rc, want 2"
[ "$(wc -l <<<"$err")" -eq 1 ] || fail "an unknown chart gave more than one line: $err"
echo "ok: forager monitors ($reqs requirements on fixed, $paper on paper)"
