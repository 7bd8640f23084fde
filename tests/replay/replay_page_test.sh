#!/usr/bin/env bash
# The replay page: forager sim --html and forager replay (a simulated trace, a
# brick's trace without poses, a checker's counterexample) write pages that
# replay_page.mjs drives in headless Chromium; here the pages' size, bytes and
# offline-ness, and the command line's bad inputs (exit 2, one line, nothing
# written).
# Usage: replay_page_test.sh FORAGER NODE_MODULES
set -uo pipefail
forager=$1
modules=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d /tmp/forager-replay.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v chromium >/dev/null || fail "chromium is not installed (setup.sh installs it)"
[ -d "$modules/playwright-core" ] || fail "no playwright-core in $modules: run ./setup.sh test"

# The default 20-minute mission: at most 1 MB, the same bytes every time.
"$forager" sim --seed 1 --trace "$tmp/run.csv" --html "$tmp/run.html" >/dev/null || fail "forager sim --html"
size=$(stat -c %s "$tmp/run.html")
[ "$size" -le 1000000 ] || fail "the seed-1 page is $size bytes (at most 1000000)"
"$forager" sim --seed 1 --html "$tmp/again.html" >/dev/null || fail "forager sim --html (again)"
cmp -s "$tmp/run.html" "$tmp/again.html" || fail "two runs of forager sim --seed 1 --html wrote different pages"
grep -qE '<(script|link|img)[^>]* (src|href)=' "$tmp/run.html" && fail "the page loads an external resource"
grep -q '<svg' "$tmp/run.html" || fail "the page has no chart drawing"

# A brick's trace (no pose) and paper's home-area livelock.
awk -F, 'BEGIN { OFS = "," } NR > 1 { $2 = ""; $3 = ""; $4 = "" } { print }' "$tmp/run.csv" >"$tmp/brick.csv"
"$forager" replay "$tmp/brick.csv" --html "$tmp/brick.html" || fail "forager replay brick.csv"
"$forager" check --chart paper --trace-dir "$tmp/traces" >/dev/null
[ -f "$tmp/traces/livelock-2.json" ] || fail "forager check --chart paper wrote no traces/livelock-2.json"
cp "$tmp/traces/livelock-2.json" "$tmp/trap.json"
"$forager" replay "$tmp/trap.json" --html "$tmp/trap.html" || fail "forager replay livelock-2.json"
node "$here/replay_page.mjs" "$modules" "$tmp" || exit 1

# Bad input: exit 2, one line naming what is wrong, no page.
bad() { # NAME EXPECTED-TEXT COMMAND...: the command must fail so
  local name=$1 want=$2 rc
  shift 2
  "$@" >/dev/null 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($(head -c 300 "$tmp/err"))"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$name: $(wc -l <"$tmp/err") lines of error: $(cat "$tmp/err")"
  grep -qF -- "$want" "$tmp/err" || fail "$name: the error does not say '$want': $(cat "$tmp/err")"
  [ ! -e "$tmp/out.html" ] || fail "$name: a page was written"
}
printf 't,x\n1,2\n' >"$tmp/bad.csv"
bad "a CSV that is not a trace" "bad.csv:1: not a forager trace" "$forager" replay "$tmp/bad.csv" --html "$tmp/out.html"
head -n 1 "$tmp/run.csv" >"$tmp/empty.csv"
bad "a trace with no tick" "empty.csv:2: no tick" "$forager" replay "$tmp/empty.csv" --html "$tmp/out.html"
printf '{"steps": []}\n' >"$tmp/bad.json"
bad "JSON that is not a trace" "not a forager trace" "$forager" replay "$tmp/bad.json" --html "$tmp/out.html"
printf '{"forager_trace": 1, ' >"$tmp/cut.json"
bad "a cut JSON trace" "cut.json: not a forager trace" "$forager" replay "$tmp/cut.json" --html "$tmp/out.html"
bad "a trace of another chart" "run.csv:" "$forager" replay "$tmp/run.csv" --chart paper --html "$tmp/out.html"
grep -q -- "--chart" "$tmp/err" || fail "a trace of another chart: the error does not suggest --chart: $(cat "$tmp/err")"
bad "an unwritable page (replay)" "$tmp/no/out.html" "$forager" replay "$tmp/run.csv" --html "$tmp/no/out.html"
bad "an unwritable page (sim)" "$tmp/no/out.html" "$forager" sim --seed 1 --duration 5 --html "$tmp/no/out.html"
# Without Graphviz the page cannot draw its chart: one line, nothing written.
mkdir "$tmp/nodot"
PATH="$tmp/nodot" "$forager" sim --seed 1 --duration 5 --html "$tmp/out.html" >/dev/null 2>"$tmp/err" && fail "sim --html without dot succeeded"
grep -q "Graphviz" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "sim --html without dot: $(cat "$tmp/err")"
[ ! -e "$tmp/out.html" ] || fail "sim --html without dot wrote a page"
echo "replay page: ok"
