#!/usr/bin/env bash
# Issue 15's goal table (docs/sweeps.md): `fixed` beside `fixed-v1` (before
# changes 21-23) and `paper`, on held-out seeds of the default arena and of the
# paper family, 1560 s (the paper's four work cycles); every rate with its
# Wilson interval, from `forager report --goal`.
#   bench/goal.sh FORAGER OUTDIR [--jobs N] [--arena-seeds A-B] [--space-seeds A-B]
# The sweeps resume: run it again and only the missing seeds run.
set -euo pipefail
usage() {
  echo "usage: $0 FORAGER OUTDIR [--jobs N] [--arena-seeds A-B] [--space-seeds A-B]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
forager=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2"
out=$(cd "$2" && pwd)
shift 2
jobs=2 arena_seeds=100001-101000 space_seeds=200001-200300
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || usage
  case $1 in
    --jobs) jobs=$2 ;;
    --arena-seeds) arena_seeds=$2 ;;
    --space-seeds) space_seeds=$2 ;;
    *) usage ;;
  esac
  shift 2
done
[ -x "$forager" ] || { echo "$0: no forager at $forager" >&2; exit 2; }
# From the checkout's root, so the space is named spaces/paper-family.toml in every line.
cd "$(dirname "$0")/.."
# The seed range is in each file's name: a folder reused with other seeds never mixes them into one table.
arena=arena-$arena_seeds space=space-$space_seeds
for chart in fixed fixed-v1 paper; do
  echo "goal: default arena, $chart" >&2
  "$forager" sweep --seeds "$arena_seeds" --chart "$chart" --duration 1560 --jobs "$jobs" --out "$out/$arena-$chart.jsonl" 2>/dev/null
  echo "goal: paper family, $chart" >&2
  "$forager" sweep --space spaces/paper-family.toml --seeds "$space_seeds" --chart "$chart" --duration 1560 --jobs "$jobs" \
    --out "$out/$space-$chart.jsonl" 2>/dev/null
done
echo "Held-out seeds: default arena $arena_seeds, paper family (spaces/paper-family.toml) $space_seeds; --duration 1560."
echo
echo "Default arena:"
echo
"$forager" report --goal "$out/$arena.md" "$out/$arena"-{fixed,fixed-v1,paper}.jsonl >/dev/null
cat "$out/$arena.md"
echo
echo "Paper family:"
echo
"$forager" report --goal "$out/$space.md" "$out/$space"-{fixed,fixed-v1,paper}.jsonl >/dev/null
cat "$out/$space.md"
