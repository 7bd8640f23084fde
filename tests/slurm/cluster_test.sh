#!/usr/bin/env bash
# forager on a real Slurm: a one-node cluster of its own (bench/slurm/one_node.sh:
# munge key, slurm.conf, state and logs in WORK, ports of its own, loopback),
# a 40-seed sweep and a small falsify run as `sbatch --array=1-4 --wait` jobs
# (bench/slurm/*.sbatch), merged and compared with the same work run locally
# with --jobs 2: the sweep's lines without wall times byte for byte after
# sorting by seed, the falsify summaries without wall times. Every daemon it
# started is stopped by its PID, also on failure. Fails (never skips) when
# the daemons cannot start: not root, no slurm-wlm or munge.
#   tests/slurm/cluster_test.sh FORAGER SOURCE_ROOT WORK
set -u
forager=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$2" && pwd)
mkdir -p "$3"
work=$(cd "$3" && pwd)
fail() {
  echo "FAIL: $*"
  exit 1
}
. "$root/bench/slurm/one_node.sh"
trap one_node_stop EXIT
# An interrupt runs the EXIT trap too. CTest's timeout kills the test's process
# tree with SIGKILL, which no trap sees: the next run in this folder stops what
# that one left (one_node_start, one_node_stop_stale).
trap 'exit 1' INT TERM
t0=$(date +%s)
one_node_start "$work/cluster" 2>"$work/start.err" || fail "the one-node Slurm did not start: $(cat "$work/start.err")"
# After the start: it stops an earlier run's jobs, which could still write here.
rm -rf "$work/sweep" "$work/falsify" "$work/smc" "$work/local"
mkdir -p "$work/local"
echo "cluster up in $(($(date +%s) - t0)) s: $(sinfo -h -N -o '%N %t %c CPUs')"

# smc: Wald's test as 4 array tasks sharing the first 120 missions, merged and
# decided without a mission of its own, against one local run.
smc_test() {
  smc_args=('Pr[<=60](<> escaped) <= 0.05' --chart paper)
  sbatch --wait --array=1-4 --chdir="$work" --output="$work/smc-%a.log" "$root/bench/slurm/smc.sbatch" "$work/smc" \
    "${smc_args[@]}" --max-missions 120 >"$work/sbatch-smc.txt" 2>&1 || fail "sbatch smc: $(cat "$work/sbatch-smc.txt" "$work"/smc-*.log)"
  cat "$work"/smc/part-*.jsonl >"$work/smc-all.jsonl"
  [ "$(wc -l <"$work/smc-all.jsonl")" -eq 120 ] || fail "the smc parts hold $(wc -l <"$work/smc-all.jsonl") lines, want 120"
  "$forager" smc "${smc_args[@]}" --out "$work/smc-all.jsonl" --json "$work/smc-merged.json" >"$work/smc-merged.txt" 2>/dev/null
  "$forager" smc "${smc_args[@]}" --jobs 2 --json "$work/smc-local.json" >"$work/smc-local.txt" 2>/dev/null
  cmp -s "$work/smc-merged.txt" "$work/smc-local.txt" || fail "the merged smc decision differs: $(cat "$work/smc-merged.txt" "$work/smc-local.txt")"
  grep -q '"written": 0' "$work/smc-merged.json" || fail "the merged smc decision ran missions of its own"
  echo "smc: 4 parts merged = local --jobs 2 ($(head -1 "$work/smc-local.txt")), $(($(date +%s) - t0)) s so far"
}

# A sweep line without what its input does not decide (the wall time) or
# what says which shard ran it; sorted by seed.
lines_of() {
  sed -E 's/,"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+)//g; s/"(wall_s|shard|seeds)":("[^"]*"|[-0-9.eE+]+),//g' "$@" |
    sed -E 's/^(.*"seed":([0-9]+).*)$/\2 \1/' | sort -n -k1,1 | cut -d' ' -f2-
}

# The sweep: 40 seeds, 4 array tasks, against one local run.
export FORAGER=$forager
sweep_args=(--seeds 1-40 --chart fixed --duration 300)
sbatch --wait --array=1-4 --chdir="$work" --output="$work/sweep-%a.log" "$root/bench/slurm/sweep.sbatch" "$work/sweep" \
  "${sweep_args[@]}" >"$work/sbatch-sweep.txt" 2>&1 || fail "sbatch sweep: $(cat "$work/sbatch-sweep.txt" "$work"/sweep-*.log)"
"$forager" sweep "${sweep_args[@]}" --jobs 2 --out "$work/local/sweep.jsonl" 2>/dev/null || fail "local sweep failed"
parts=("$work"/sweep/part-*.jsonl)
[ "${#parts[@]}" -eq 4 ] || fail "want 4 parts, got ${#parts[@]}: ${parts[*]}"
[ "$(cat "${parts[@]}" | wc -l)" -eq 40 ] || fail "the parts hold $(cat "${parts[@]}" | wc -l) lines, want 40"
lines_of "${parts[@]}" >"$work/sweep-merged.jsonl"
lines_of "$work/local/sweep.jsonl" >"$work/sweep-local.jsonl"
cmp -s "$work/sweep-merged.jsonl" "$work/sweep-local.jsonl" ||
  fail "merged Slurm sweep differs from the local one: $(diff "$work/sweep-merged.jsonl" "$work/sweep-local.jsonl" | head -c 600)"
"$forager" report --whole "${parts[@]}" >"$work/report-merged.txt" 2>"$work/report-merged.err" ||
  fail "forager report over the parts: $(cat "$work/report-merged.err")"
"$forager" report "$work/local/sweep.jsonl" >"$work/report-local.txt" || fail "forager report over the local sweep"
cmp -s "$work/report-merged.txt" "$work/report-local.txt" || fail "the report of the parts differs from the local one"
# A task killed mid-part and run again alone resumes it: keep part 2's first 6
# lines and half of the 7th, and resubmit shard 2 of 4 alone.
head -n 6 "$work/sweep/part-2.jsonl" >"$work/part-2.cut"
tail -n 4 "$work/sweep/part-2.jsonl" | head -n 1 | head -c 50 >>"$work/part-2.cut"
mv "$work/part-2.cut" "$work/sweep/part-2.jsonl"
FORAGER_SHARDS=4 sbatch --wait --array=2 --chdir="$work" --output="$work/resume-%a.log" "$root/bench/slurm/sweep.sbatch" "$work/sweep" \
  "${sweep_args[@]}" >"$work/sbatch-resume.txt" 2>&1 || fail "sbatch resume: $(cat "$work/sbatch-resume.txt" "$work"/resume-*.log)"
grep -q "^forager sweep: 4 missions written" "$work/resume-2.log" || fail "shard 2 did not resume with 4 missions: $(cat "$work/resume-2.log")"
cmp -s <(lines_of "${parts[@]}") "$work/sweep-local.jsonl" || fail "the resumed part 2 differs from the local sweep"
echo "sweep: 4 parts merged = local --jobs 2 (40 lines, report identical; part 2 resumed), $(($(date +%s) - t0)) s so far"
# A part left out is named, and so is a part given twice; neither passes --whole.
if "$forager" report --whole "$work/sweep/part-1.jsonl" "$work/sweep/part-2.jsonl" "$work/sweep/part-4.jsonl" >/dev/null 2>"$work/report-3.err"; then
  fail "forager report without part 3 exited 0"
fi
grep -q "shard 3/4 of seeds 1-40 is missing (10 seeds: 3, 7, 11, 15, 19, ...): no line of it in $work/sweep/part-1.jsonl, " \
  "$work/report-3.err" || fail "forager report without part 3 did not name it: $(cat "$work/report-3.err")"
if "$forager" report --whole "${parts[@]}" "$work/sweep/part-2.jsonl" >/dev/null 2>"$work/report-2.err"; then
  fail "forager report with part 2 twice exited 0"
fi
grep -q "10 seeds twice in $work/sweep/part-2.jsonl" "$work/report-2.err" || fail "part 2 twice not named: $(cat "$work/report-2.err")"

# falsify: 6 trials of each method as 4 array tasks (shards of 2, 2, 1 and 1
# trials), merged, against one local run.
falsify_args=(--chart fixed --space "$root/tests/falsify/near-line-space.toml" --property inside,no-stuck,cover:3
  --trials 6 --budget 8 --flaky 2 --shrink-budget 10)
sbatch --wait --array=1-4 --chdir="$work" --output="$work/falsify-%a.log" "$root/bench/slurm/falsify.sbatch" "$work/falsify" \
  "${falsify_args[@]}" >"$work/sbatch-falsify.txt" 2>&1 || fail "sbatch falsify: $(cat "$work/sbatch-falsify.txt" "$work"/falsify-*.log)"
rc=0
"$forager" falsify "${falsify_args[@]}" --jobs 2 --out "$work/local/falsify" >"$work/falsify-local.txt" || rc=$?
[ "$rc" -le 1 ] || fail "local falsify exited $rc"
rc_merged=0
"$forager" falsify --merge "$work"/falsify/shard-* >"$work/falsify-merged.txt" 2>"$work/falsify-merged.err" || rc_merged=$?
[ "$rc_merged" = "$rc" ] || fail "falsify --merge exited $rc_merged, the local run $rc: $(cat "$work/falsify-merged.err")"
# The summary without its two wall-time columns (missions s, search %).
summary_of() { sed -E '/^(corners|uniform|cem) /s/ +[0-9.]+ +[0-9.]+$//' "$1"; }
cmp -s <(summary_of "$work/falsify-merged.txt") <(summary_of "$work/falsify-local.txt") ||
  fail "merged falsify summary differs from the local one: $(diff <(summary_of "$work/falsify-merged.txt") <(summary_of "$work/falsify-local.txt"))"
found=$(grep -c '\.toml  ' "$work/falsify-local.txt")
[ "$found" -ge 1 ] || fail "the falsify run found nothing: a comparison of empty summaries"
# Every file a violation left, in exactly one shard, the same as the local
# run's but for the header lines that quote the command (--shard, --out).
for f in "$work"/local/falsify/*; do
  name=$(basename "$f")
  case $name in results.csv | summary.txt) continue ;; esac
  copies=("$work"/falsify/shard-*/"$name")
  [ "${#copies[@]}" -eq 1 ] && [ -f "${copies[0]}" ] || fail "falsify's $name is in ${#copies[@]} shards"
  cmp -s <(sed -E '/^# (found by|replay): /d' "$f") <(sed -E '/^# (found by|replay): /d' "${copies[0]}") ||
    fail "falsify's $name differs between ${copies[0]} and the local run"
done
# results.csv: the shards' rows are the local run's, but for the wall time.
rows_of() { tail -n +2 -q "$@" | sed -E 's/^([^,]*,"[^"]*",[^,]*,)[0-9.]+,/\1-,/' | sort; }
cmp -s <(rows_of "$work"/falsify/shard-*/results.csv) <(rows_of "$work/local/falsify/results.csv") ||
  fail "the shards' results.csv rows differ from the local run's"
# Resubmitted, a finished shard is skipped and an unfinished one (no
# trials.jsonl: killed before its end) runs again from its start.
rm "$work/falsify/shard-3/trials.jsonl"
FORAGER_SHARDS=4 sbatch --wait --array=3-4 --chdir="$work" --output="$work/refalsify-%a.log" "$root/bench/slurm/falsify.sbatch" \
  "$work/falsify" "${falsify_args[@]}" >"$work/sbatch-refalsify.txt" 2>&1 || fail "sbatch falsify again: $(cat "$work/sbatch-refalsify.txt")"
grep -q "shard 4/4 is finished" "$work/refalsify-4.log" || fail "finished shard 4 ran again: $(cat "$work/refalsify-4.log")"
[ -f "$work/falsify/shard-3/trials.jsonl" ] || fail "unfinished shard 3 did not run again: $(cat "$work/refalsify-3.log")"
"$forager" falsify --merge "$work"/falsify/shard-* >"$work/falsify-merged.txt" 2>&1 || [ $? -le 1 ] || fail "falsify --merge after the rerun"
cmp -s <(summary_of "$work/falsify-merged.txt") <(summary_of "$work/falsify-local.txt") || fail "merged falsify summary after the rerun differs"
# A shard left out stops the merge, naming it.
if "$forager" falsify --merge "$work/falsify/shard-1" "$work/falsify/shard-2" "$work/falsify/shard-4" >/dev/null 2>"$work/merge-3.err"; then
  fail "falsify --merge without shard 3 exited 0"
fi
grep -q "shard 3/4 is missing: not among $work/falsify/shard-1, $work/falsify/shard-2, $work/falsify/shard-4" "$work/merge-3.err" ||
  fail "falsify --merge without shard 3 did not name it: $(cat "$work/merge-3.err")"
echo "falsify: 4 shards merged = local --jobs 2 ($found violations, every file the same), $(($(date +%s) - t0)) s so far"
smc_test
