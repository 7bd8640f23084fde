#!/usr/bin/env bash
# What going through Slurm costs: 200 default missions as 4 array tasks of
# bench/slurm/sweep.sbatch on a one-node Slurm of its own (one_node.sh), against
# `forager sweep --jobs 2` on the same machine; the same lines either way.
# Prints both wall times: the array's from submission to its last task's
# end seen by polling squeue every 0.2 s, and as `sbatch --wait` returns
# (it polls more slowly).
#   bench/slurm/overhead.sh FORAGER WORK [SEEDS]      (SEEDS: default 1-200)
# Needs root, slurm-wlm and munge; uses both cores for a minute.
set -euo pipefail
forager=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2"
work=$(cd "$2" && pwd)
seeds=${3:-1-200}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/one_node.sh"
trap one_node_stop EXIT
one_node_start "$work/cluster"
export FORAGER=$forager
rm -rf "$work/local.jsonl" "$work/polled" "$work/waited"
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

t0=$(now)
"$forager" sweep --seeds "$seeds" --jobs 2 --out "$work/local.jsonl" 2>/dev/null
local_s=$(secs "$t0" "$(now)")

t0=$(now)
id=$(sbatch --parsable --array=1-4 --chdir="$work" --output=/dev/null "$here/sweep.sbatch" "$work/polled" --seeds "$seeds")
while [ -n "$(squeue -h -j "$id" 2>/dev/null)" ]; do sleep 0.2; done
polled_s=$(secs "$t0" "$(now)")

t0=$(now)
sbatch --wait --array=1-4 --chdir="$work" --output=/dev/null "$here/sweep.sbatch" "$work/waited" --seeds "$seeds" >/dev/null
waited_s=$(secs "$t0" "$(now)")

strip() { sed -E 's/,"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+)//g; s/"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+),//g' "$@" | sort; }
same=no
cmp -s <(strip "$work"/polled/part-*.jsonl) <(strip "$work/local.jsonl") && same=yes
n=$(wc -l <"$work/local.jsonl")
echo "missions: $n (seeds $seeds), $(nproc) cores; Slurm's lines = the local ones: $same"
echo "local  forager sweep --jobs 2:          $local_s s"
echo "slurm  4 array tasks, squeue polled:    $polled_s s ($(awk -v a="$local_s" -v b="$polled_s" 'BEGIN { printf "%+.0f%%", 100 * (b - a) / a }'))"
echo "slurm  4 array tasks, sbatch --wait:    $waited_s s ($(awk -v a="$local_s" -v b="$waited_s" 'BEGIN { printf "%+.0f%%", 100 * (b - a) / a }'))"
echo "missions per core per second (local): $(awk -v n="$n" -v s="$local_s" -v c="$(nproc)" 'BEGIN { printf "%.2f", n / s / c }')"
