#!/usr/bin/env bash
# One shard of a forager sweep per Slurm array task (docs/sweeps.md, "On a cluster").
#   sbatch --array=1-N bench/slurm/sweep.sbatch OUTDIR --seeds A-B [forager sweep options]
# Task I of 1-N runs `forager sweep --shard I/N ... --out OUTDIR/part-I.jsonl`.
# The array task ID is the shard number, so arrays start at 1; N is
# SLURM_ARRAY_TASK_COUNT, or FORAGER_SHARDS when it is set: to run shard 3 of 8
# again alone, FORAGER_SHARDS=8 sbatch --array=3 ... . A task that is requeued
# or run again resumes: the sweep skips the seeds already in its part.
# FORAGER: the binary (default: forager on PATH); FORAGER_JOBS: threads per
# task (default: SLURM_CPUS_PER_TASK, else 1).
#SBATCH --job-name=forager-sweep
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --output=forager-sweep-%A_%a.log
set -euo pipefail
[ $# -ge 1 ] || { echo "sweep.sbatch: usage: sbatch --array=1-N sweep.sbatch OUTDIR --seeds A-B [options]" >&2; exit 2; }
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?sweep.sbatch: not an array task: submit it with sbatch --array=1-N}"
if [ -n "${FORAGER_SHARDS:-}" ]; then
  n=$FORAGER_SHARDS
elif [ "$SLURM_ARRAY_TASK_MIN" = 1 ] && [ "$SLURM_ARRAY_TASK_MAX" = "$SLURM_ARRAY_TASK_COUNT" ]; then
  n=$SLURM_ARRAY_TASK_COUNT
else
  echo "sweep.sbatch: array $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX with $SLURM_ARRAY_TASK_COUNT tasks is not 1-N: set FORAGER_SHARDS=N" >&2
  exit 2
fi
i=$SLURM_ARRAY_TASK_ID
mkdir -p "$out"
exec "${FORAGER:-forager}" sweep "$@" --shard "$i/$n" --jobs "${FORAGER_JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --out "$out/part-$i.jsonl"
