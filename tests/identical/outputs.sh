#!/usr/bin/env bash
# Writes every output a refactor must keep byte-identical, from one forager
# binary, into OUT (docs/architecture.md, "Refactors keep behaviour"):
#   traces and reports of `forager sim` for seeds 1-20 of both charts, the
#   check reports (JSON and text) of both charts with both exits, their Promela
#   models and DOT drawings, `forager sweep --seeds 1-50` lines without wall
#   times, the seed-1 SVG and replay page, seeds 1-3 with every fault and
#   with the edge-follow exit, and a small `forager falsify` run's files.
#   tests/identical/outputs.sh BIN OUT
set -euo pipefail
bin=$1
out=$2
rm -rf "$out"
mkdir -p "$out"

for chart in paper fixed; do
  for exit in backoff-turn edge-follow; do
    tag=$chart-$exit
    "$bin" dot --chart "$chart" --exit-home "$exit" -o "$out/$tag.dot"
    "$bin" summary --chart "$chart" --exit-home "$exit" >"$out/$tag.summary.txt"
    rc=0
    "$bin" check --chart "$chart" --exit-home "$exit" --json "$out/$tag.check.json" \
      --promela "$out/$tag.pml" --trace-dir "$out/$tag.traces" >"$out/$tag.check.txt" || rc=$?
    [ "$rc" -le 1 ] || { echo "outputs: check --chart $chart --exit-home $exit exited $rc" >&2; exit 1; }
    echo "$rc" >"$out/$tag.check.rc"
    # The two timings are the only parts of a check report that its input does not decide.
    sed -Ei 's/"(check|explore)_ms": [-0-9.eE+]+/"\1_ms": 0/' "$out/$tag.check.json"
    sed -Ei 's/ in [0-9.eE+-]+ ms; checks took [0-9.eE+-]+ ms/ in - ms; checks took - ms/' "$out/$tag.check.txt"
  done
  for seed in $(seq 1 20); do
    "$bin" sim --chart "$chart" --seed "$seed" --trace "$out/sim-$chart-$seed.csv" \
      --json "$out/sim-$chart-$seed.json" >"$out/sim-$chart-$seed.txt"
  done
  # A sweep line's wall time is the one field that is not determined by its input.
  "$bin" sweep --seeds 1-50 --chart "$chart" --jobs 2 --out "$out/sweep-$chart.raw.jsonl" 2>/dev/null
  sed -E 's/"wall_s":[-0-9.eE+]+,?//' "$out/sweep-$chart.raw.jsonl" | sort >"$out/sweep-$chart.jsonl"
  rm "$out/sweep-$chart.raw.jsonl"
done
"$bin" sim --seed 1 --svg "$out/seed1.svg" --html "$out/seed1.html" >/dev/null
# Fault injection and the paper's first exit, a few seeds each: the parts of the
# mission loop that default missions do not exercise.
for seed in 1 2 3; do
  "$bin" sim --chart fixed --seed "$seed" --noise 2 --drop 0.1 --touch-stuck 10-20 --imbalance 0.1 --battery 7100 \
    --trace "$out/sim-faults-$seed.csv" --json "$out/sim-faults-$seed.json" >"$out/sim-faults-$seed.txt"
  for chart in paper fixed; do
    "$bin" sim --chart "$chart" --seed "$seed" --exit-home edge-follow --trace "$out/sim-$chart-edge-$seed.csv" \
      --json "$out/sim-$chart-edge-$seed.json" >"$out/sim-$chart-edge-$seed.txt"
  done
done
# The sim reports print wall-clock speed too: keep only what the mission decides.
for f in "$out"/sim-*.txt; do
  grep -vE 'wall|real time|x real' "$f" >"$f.tmp" || true
  mv "$f.tmp" "$f"
done
for f in "$out"/sim-*.json; do
  sed -E 's/"wall_s": [-0-9.eE+]+,?//' "$f" >"$f.tmp"
  mv "$f.tmp" "$f"
done
# A falsify run, every method: the shrunk scenarios, their traces, pictures and
# counterexamples, and results.csv; without what its input does not decide (the
# wall times, and the paths in the headers' command and replay lines).
root=$(cd "$(dirname "$0")/../.." && pwd)
rc=0
"$bin" falsify --chart paper --space "$root/spaces/paper-family.toml" --property inside --trials 2 --budget 30 --flaky 4 \
  --shrink-budget 60 --jobs 2 --out "$out/falsify" >/dev/null || rc=$?
[ "$rc" -le 1 ] || { echo "outputs: falsify exited $rc" >&2; exit 1; }
rm "$out/falsify/summary.txt"
sed -i -E 's/^(([^,]*,){3})[0-9.]+,/\1-,/' "$out/falsify/results.csv"
sed -i -E '/^# (found by|replay): /d' "$out"/falsify/*.toml
