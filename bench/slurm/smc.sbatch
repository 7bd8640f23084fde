#!/usr/bin/env bash
# One shard of a forager smc study per Slurm array task (docs/smc.md, "On a cluster").
#   sbatch --array=1-N bench/slurm/smc.sbatch OUTDIR QUERY [forager smc options]
# Task I of 1-N runs `forager smc QUERY --shard I/N ... --out OUTDIR/part-I.jsonl`:
# for a test or an estimate over seeds, its share of the first --max-missions
# missions (give it); for --method ce-is, the cross-entropy levels (every task
# fits the same model) and its share of the estimate's missions. Then, on any
# machine: cat OUTDIR/part-*.jsonl > all.jsonl; forager smc QUERY [options]
# --out all.jsonl decides from the lines, running none it finds there. N is
# SLURM_ARRAY_TASK_COUNT, or FORAGER_SHARDS when it is set (one task run again
# alone); a requeued task resumes its part.
# FORAGER: the binary (default: forager on PATH); FORAGER_JOBS: threads per
# task (default: SLURM_CPUS_PER_TASK, else 1).
#SBATCH --job-name=forager-smc
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --output=forager-smc-%A_%a.log
set -euo pipefail
[ $# -ge 2 ] || { echo "smc.sbatch: usage: sbatch --array=1-N smc.sbatch OUTDIR QUERY [options]" >&2; exit 2; }
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?smc.sbatch: not an array task: submit it with sbatch --array=1-N}"
if [ -n "${FORAGER_SHARDS:-}" ]; then
  n=$FORAGER_SHARDS
elif [ "$SLURM_ARRAY_TASK_MIN" = 1 ] && [ "$SLURM_ARRAY_TASK_MAX" = "$SLURM_ARRAY_TASK_COUNT" ]; then
  n=$SLURM_ARRAY_TASK_COUNT
else
  echo "smc.sbatch: array $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX with $SLURM_ARRAY_TASK_COUNT tasks is not 1-N: set FORAGER_SHARDS=N" >&2
  exit 2
fi
i=$SLURM_ARRAY_TASK_ID
mkdir -p "$out"
exec "${FORAGER:-forager}" smc "$@" --shard "$i/$n" --jobs "${FORAGER_JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --out "$out/part-$i.jsonl"
