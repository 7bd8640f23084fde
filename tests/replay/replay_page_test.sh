#!/usr/bin/env bash
# The replay page in headless Chromium: opened at a time (#t=...), it shows the
# state the trace has at that tick, and its canvas is not blank; the same for a
# trace without poses, as forager-ev3 writes on a brick.
# Usage: replay_page_test.sh FORAGER
set -uo pipefail
forager=$1
tmp=$(mktemp -d /tmp/forager-replay.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v chromium >/dev/null || fail "chromium is not installed (setup.sh installs it)"
# --user-data-dir per run: parallel tests must not share a profile.
dom() { timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/profile-$2" --dump-dom "file://$1" 2>/dev/null; }
attr() { sed -n "s/.*<body[^>]* data-$1=\"\([^\"]*\)\".*/\1/p" "$2" | head -n 1; }

"$forager" sim --chart fixed --seed 2 --duration 120 --trace "$tmp/run.csv" --html "$tmp/run.html" --svg "$tmp/run.svg" >/dev/null ||
  fail "forager sim --html"
grep -q '<script src=' "$tmp/run.html" && fail "the page loads an external script"
grep -q '<polyline' "$tmp/run.svg" || fail "the SVG has no path"
for at in 5 47.3 100; do
  dom "$tmp/run.html#t=$at" "a$at" >"$tmp/dom.html" || fail "chromium could not open the page"
  t=$(attr t "$tmp/dom.html"); state=$(attr state "$tmp/dom.html"); inked=$(attr inked "$tmp/dom.html")
  [ -n "$t" ] && [ -n "$state" ] || fail "no state shown at t=$at"
  want=$(awk -F, -v t="$t" 'NR > 1 && $1 == t { print $11; exit }' "$tmp/run.csv")
  [ "$state" = "$want" ] || fail "at t=$t the page shows '$state', the trace has '$want'"
  awk -v a="$at" -v t="$t" 'BEGIN { exit !(t <= a && a - t < 0.2) }' || fail "asked for t=$at, shown t=$t"
  [ "${inked:-0}" -gt 20000 ] || fail "canvas nearly blank at t=$at ($inked pixels drawn)"
  grep -q "id=\"state\">$state<" "$tmp/dom.html" || fail "state text not on the page at t=$at"
done

# A brick's trace: no pose, no arena; the page still replays state and readings.
awk -F, 'BEGIN { OFS = "," } NR > 1 { $2 = ""; $3 = ""; $4 = "" } { print }' "$tmp/run.csv" >"$tmp/brick.csv"
"$forager" replay "$tmp/brick.csv" --html "$tmp/brick.html" || fail "forager replay"
dom "$tmp/brick.html#t=47.3" brick >"$tmp/dom.html" || fail "chromium could not open the brick page"
t=$(attr t "$tmp/dom.html"); state=$(attr state "$tmp/dom.html")
want=$(awk -F, -v t="$t" 'NR > 1 && $1 == t { print $11; exit }' "$tmp/run.csv")
[ -n "$state" ] && [ "$state" = "$want" ] || fail "brick page at t=$t shows '$state', the trace has '$want'"
[ "$(attr inked "$tmp/dom.html")" -gt 500 ] || fail "brick page canvas blank"
printf 't,x\n1,2\n' >"$tmp/bad.csv"
"$forager" replay "$tmp/bad.csv" --html "$tmp/bad.html" 2>"$tmp/err" && fail "a bad trace was accepted"
grep -q "bad.csv:1: not a forager trace" "$tmp/err" || fail "bad trace not named: $(cat "$tmp/err")"
[ ! -e "$tmp/bad.html" ] || fail "a bad trace left a page"
echo "replay page: ok"
