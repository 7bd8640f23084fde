#!/usr/bin/env bash
# Qt SCXML runs `forager export --format scxml` beside the compiled Boost.MSM
# chart: the same state path after every tick of the checker's counterexamples
# and of SEQUENCES random admissible sequences (seeded). With MUTANT, the
# export with each state's transitions put back in table order must differ
# (it shows the test can fail, and that MSM's priority is what makes paper agree).
# Usage: scxml_vs_msm_test.sh FORAGER RUNNER CHART EXIT-HOME SEQUENCES [MUTANT]
set -uo pipefail
forager=$1 runner=$2 chart=$3 exit_home=$4 sequences=$5 mutant=${6:-}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x "$runner" ] || fail "no Qt SCXML runner ($runner)"
tmp=$(mktemp -d /tmp/forager-scxml.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$forager" export --chart "$chart" --exit-home "$exit_home" --format scxml -o "$tmp/chart.scxml" || fail "forager export"
if [ -z "$mutant" ]; then
  "$runner" "$chart" "$exit_home" "$tmp/chart.scxml" "$sequences" 1 || fail "Qt SCXML and Boost.MSM differ on $chart ($exit_home)"
  echo "scxml vs msm: ok"
  exit 0
fi
awk -f "$here/table_order.awk" "$tmp/chart.scxml" >"$tmp/table-order.scxml"
cmp -s "$tmp/chart.scxml" "$tmp/table-order.scxml" && fail "the mutant is the export"
"$runner" "$chart" "$exit_home" "$tmp/table-order.scxml" "$sequences" 1 >"$tmp/out" 2>&1
rc=$?
cat "$tmp/out"
[ "$rc" -eq 1 ] || fail "rows in table order: the runner exited $rc, not 1 (a mismatch)"
grep -q "^MISMATCH on " "$tmp/out" || fail "rows in table order: no mismatch printed"
echo "scxml vs msm, rows in table order: differs, as it must"
