#!/usr/bin/env bash
# One shard of a forager falsify study per Slurm array task (docs/sweeps.md, "On a cluster").
#   sbatch --array=1-N bench/slurm/falsify.sbatch OUTDIR --space FILE --property P --trials T [forager falsify options]
# Task I of 1-N runs `forager falsify --shard I/N ... --out OUTDIR/shard-I`
# (trials I, I + N, ... of every method); then
#   forager falsify --merge OUTDIR/shard-*
# prints the study's summary. The array task ID is the shard number, so arrays
# start at 1; N is SLURM_ARRAY_TASK_COUNT, or FORAGER_SHARDS when it is set
# (to run shard 3 of 8 again alone: FORAGER_SHARDS=8 sbatch --array=3 ...).
# A shard is finished when its folder has trials.jsonl (written last): a
# requeued or resubmitted task skips a finished shard and runs an unfinished
# one again from its start (falsify does not resume within a shard; more
# shards make the work lost smaller). A violation found is a result, not a
# failed task: the task exits 0 for falsify's 0 and 1.
# FORAGER: the binary (default: forager on PATH); FORAGER_JOBS: threads per
# task (default: SLURM_CPUS_PER_TASK, else 1).
#SBATCH --job-name=forager-falsify
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --output=forager-falsify-%A_%a.log
set -euo pipefail
[ $# -ge 1 ] || { echo "falsify.sbatch: usage: sbatch --array=1-N falsify.sbatch OUTDIR --space FILE --property P [options]" >&2; exit 2; }
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?falsify.sbatch: not an array task: submit it with sbatch --array=1-N}"
if [ -n "${FORAGER_SHARDS:-}" ]; then
  n=$FORAGER_SHARDS
elif [ "$SLURM_ARRAY_TASK_MIN" = 1 ] && [ "$SLURM_ARRAY_TASK_MAX" = "$SLURM_ARRAY_TASK_COUNT" ]; then
  n=$SLURM_ARRAY_TASK_COUNT
else
  echo "falsify.sbatch: array $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX with $SLURM_ARRAY_TASK_COUNT tasks is not 1-N: set FORAGER_SHARDS=N" >&2
  exit 2
fi
i=$SLURM_ARRAY_TASK_ID
dir=$out/shard-$i
if [ -f "$dir/trials.jsonl" ]; then
  echo "falsify.sbatch: shard $i/$n is finished ($dir/trials.jsonl): nothing to do"
  exit 0
fi
mkdir -p "$out"
rm -rf "$dir" # an unfinished shard (killed, node lost) starts again
rc=0
"${FORAGER:-forager}" falsify "$@" --shard "$i/$n" --jobs "${FORAGER_JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --out "$dir" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"
