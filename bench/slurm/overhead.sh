#!/usr/bin/env bash
# What going through Slurm costs: 200 default missions as 4 array tasks of
# bench/slurm/sweep.sbatch on a one-node Slurm of its own (one_node.sh), against
# `forager sweep --jobs 2` on the same machine; the same lines either way.
# Prints the wall times: the array's from submission to its last task's
# end seen by polling squeue every 0.2 s, and as `sbatch --wait` returns
# (it polls every 2 s); the local --jobs 2 run's; and the array's 4 shards run
# locally 2 at a time, each in a session of its own like Slurm's tasks (the
# fair baseline on a machine others load: see docs/sweeps.md).
#   bench/slurm/overhead.sh FORAGER WORK [SEEDS [REPEAT]]   (default: 1-200, 3)
# Local and Slurm runs alternate REPEAT times; the best of each is printed.
# Needs root, slurm-wlm and munge; uses both cores for a minute.
set -euo pipefail
forager=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2"
work=$(cd "$2" && pwd)
seeds=${3:-1-200}
repeat=${4:-3}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/one_node.sh"
trap one_node_stop EXIT
one_node_start "$work/cluster"
export FORAGER=$forager
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }

# Local and Slurm runs alternate, the best of each kept: the machine may be shared.
local_s= polled_s= sessions_s=
for r in $(seq "$repeat"); do
  rm -rf "$work/local.jsonl" "$work/polled"
  t0=$(now)
  "$forager" sweep --seeds "$seeds" --jobs 2 --out "$work/local.jsonl" 2>/dev/null
  t=$(secs "$t0" "$(now)")
  local_s=$(min "$local_s" "$t")
  # The array's work without Slurm: its 4 shards, 2 at a time, each in a session
  # of its own as slurmd starts them (with autogroup scheduling, each session
  # gets an equal share of a busy machine's CPU: one --jobs 2 process gets one).
  rm -rf "$work/sessions"
  mkdir -p "$work/sessions"
  t0=$(now)
  printf '%s\n' 1 2 3 4 | xargs -P 2 -I{} setsid -w "$forager" sweep --seeds "$seeds" --shard {}/4 --jobs 1 \
    --out "$work/sessions/part-{}.jsonl" 2>/dev/null
  v=$(secs "$t0" "$(now)")
  sessions_s=$(min "$sessions_s" "$v")
  t0=$(now)
  id=$(sbatch --parsable --array=1-4 --chdir="$work" --output=/dev/null "$here/sweep.sbatch" "$work/polled" --seeds "$seeds")
  while [ -n "$(squeue -h -j "$id" 2>/dev/null)" ]; do sleep 0.2; done
  u=$(secs "$t0" "$(now)")
  polled_s=$(min "$polled_s" "$u")
  echo "run $r: local --jobs 2 $t s, local 4 sessions $v s, slurm $u s"
done

rm -rf "$work/waited"
t0=$(now)
sbatch --wait --array=1-4 --chdir="$work" --output=/dev/null "$here/sweep.sbatch" "$work/waited" --seeds "$seeds" >/dev/null
waited_s=$(secs "$t0" "$(now)")

strip() { sed -E 's/,"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+)//g; s/"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+),//g' "$@" | sort; }
same=no
cmp -s <(strip "$work"/polled/part-*.jsonl) <(strip "$work/local.jsonl") && same=yes
n=$(wc -l <"$work/local.jsonl")
echo "missions: $n (seeds $seeds), $(nproc) cores; Slurm's lines = the local ones: $same"
echo "local  forager sweep --jobs 2, best:    $local_s s"
echo "local  4 shards 2 at a time, sessions: $sessions_s s"
echo "slurm  4 array tasks, best, polled:    $polled_s s ($(awk -v a="$local_s" -v b="$polled_s" 'BEGIN { printf "%+.0f%%", 100 * (b - a) / a }') against --jobs 2, $(awk -v a="$sessions_s" -v b="$polled_s" 'BEGIN { printf "%+.0f%%", 100 * (b - a) / a }') against the sessions)"
echo "slurm  4 array tasks, sbatch --wait:   $waited_s s ($(awk -v a="$local_s" -v b="$waited_s" 'BEGIN { printf "%+.0f%%", 100 * (b - a) / a }'))"
echo "missions per core per second (local): $(awk -v n="$n" -v s="$local_s" -v c="$(nproc)" 'BEGIN { printf "%.2f", n / s / c }')"
