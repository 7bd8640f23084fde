#!/usr/bin/env bash
# Qt SCXML runs `forager export --format scxml` beside the compiled Boost.MSM
# chart: the same state path after every tick of the checker's counterexamples
# and of SEQUENCES random admissible sequences (seeded). With MUTANT, the export
# rewritten by tests/export/MUTANT.awk must differ, which shows the test can
# fail: table_order (each state's transitions back in table order: MSM's
# priority is what makes paper agree) or targetless_self_loops (self-loops that
# leave the state as it is, where MSM re-enters a composite's initial state).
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
[ -f "$here/$mutant.awk" ] || fail "no mutant $mutant"
awk -f "$here/$mutant.awk" "$tmp/chart.scxml" >"$tmp/mutant.scxml" || fail "mutant $mutant"
cmp -s "$tmp/chart.scxml" "$tmp/mutant.scxml" && fail "the mutant $mutant is the export"
"$runner" "$chart" "$exit_home" "$tmp/mutant.scxml" "$sequences" 1 >"$tmp/out" 2>&1
rc=$?
cat "$tmp/out"
[ "$rc" -eq 1 ] || fail "$mutant: the runner exited $rc, not 1 (a mismatch)"
grep -q "^MISMATCH on " "$tmp/out" || fail "$mutant: no mismatch printed"
echo "scxml vs msm, $mutant: differs, as it must"
