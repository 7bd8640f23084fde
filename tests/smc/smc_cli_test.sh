#!/usr/bin/env bash
# forager smc as a user meets it: bad queries and options exit 2 with one line
# naming what is wrong; the decision, counts and estimates are the same for
# any --jobs, for shards merged, and for a run resumed from its --out file.
#   tests/smc/smc_cli_test.sh FORAGER SOURCE_ROOT
set -u
forager=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# refused PATTERN ARGS...: forager smc ARGS exits 2 with one line matching PATTERN, writes no --json.
refused() {
  pattern=$1
  shift
  timeout 60 "$forager" smc "$@" --json "$tmp/refused.json" >"$tmp/stdout" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "smc $*: exited $rc, want 2: $(cat "$tmp/err")"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "smc $*: stderr is not one line: $(cat "$tmp/err")"
  grep -qE -- "$pattern" "$tmp/err" || fail "smc $*: '$(cat "$tmp/err")' does not match '$pattern'"
  [ ! -e "$tmp/refused.json" ] || fail "smc $*: wrote --json"
}
q='Pr[<=60](<> escaped)'
refused "query 'Pr\[<=60\]\(<> escape\)': column 13: unknown event 'escape'" 'Pr[<=60](<> escape)'
refused "column 13: '<> inside' holds at time 0" 'Pr[<=60](<> inside)'
refused "column 3: expected '\[' after Pr" 'Pr(<> escaped)'
refused "column 25: the probability must lie strictly between 0 and 1" 'Pr[<=60](<> escaped) <= 1.5'
refused "column 22: expected '<= THETA', '>= THETA' or the end" 'Pr[<=60](<> escaped) = 0.1'
refused "column 6: the time bound must be in" 'Pr[<=0](<> escaped)'
refused "^forager: error: --method ce-is: needs --space" "$q" --method ce-is
refused "^forager: error: --method ce-is: needs --space and an estimate" "$q <= 0.1" --method ce-is --space "$root/spaces/paper-family.toml"
refused "^forager: error: --alpha, --beta and --delta are for a query with a bound" "$q" --alpha 0.01
refused "^forager: error: --epsilon and --relative are for mc estimates" "$q" --method ce-is --space "$root/spaces/paper-family.toml" --epsilon 0.1
refused "^forager: error: --max-missions is for mc" "$q" --method ce-is --space "$root/spaces/paper-family.toml" --max-missions 10
refused "^forager: error: --epsilon and --relative are for estimates" "$q <= 0.1" --epsilon 0.01
refused "^forager: error: --population, --levels and --samples are options of --method ce-is" "$q" --samples 10
refused "^forager: error: --delta .*: the indifference region" "$q <= 0.02" --delta 0.05
refused "^forager: error: --shard: give --max-missions M" "$q <= 0.1" --shard 1/2
refused "^forager: error: --shard" "$q" --shard 3/2
refused "^forager: error: --alpha" "$q <= 0.1" --alpha nan
refused "^forager: error: --confidence" "$q" --confidence 1.5
refused "^forager: error: --confidence" "$q" --confidence 1
refused "^forager: error: --epsilon" "$q" --epsilon 0
refused "^forager: error: --alpha" "$q <= 0.1" --alpha 0
refused "^forager: error: --beta" "$q <= 0.1" --beta 0.5
refused "^forager: error: --relative" "$q" --relative 0
refused "^forager: error: --method" "$q" --method annealing
refused "^forager: error: --space" "$q" --space "$tmp/none.toml"
printf 'not json\n' >"$tmp/bad.jsonl"
refused "^forager: error: $tmp/bad.jsonl:1: not a mission record" "$q" --out "$tmp/bad.jsonl"

# One study three ways: --jobs 1, --jobs 2, and two shards merged. The result
# (decision, missions, counts) is the same; the missions' lines are too, but
# for their wall time.
result() { grep -vE '"(read_back|written)"' "$1"; }
lines() { sed -E 's/"wall_s":[0-9.e+-]+/"wall_s":0/' "$1"; }
t='Pr[<=60](<> escaped) <= 0.05'
"$forager" smc "$t" --chart paper --jobs 1 --out "$tmp/j1.jsonl" --json "$tmp/j1.json" >"$tmp/j1.txt" 2>/dev/null
rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || fail "smc --jobs 1 exited $rc: $(cat "$tmp/j1.txt")"
"$forager" smc "$t" --chart paper --jobs 2 --out "$tmp/j2.jsonl" --json "$tmp/j2.json" >"$tmp/j2.txt" 2>/dev/null
cmp -s <(result "$tmp/j1.json") <(result "$tmp/j2.json") || fail "--jobs 1 and --jobs 2 differ: $(diff <(result "$tmp/j1.json") <(result "$tmp/j2.json"))"
cmp -s "$tmp/j1.txt" "$tmp/j2.txt" || fail "--jobs 1 and 2 print differently"
cmp -s <(lines "$tmp/j1.jsonl") <(lines "$tmp/j2.jsonl") || fail "--jobs 1 and 2 write different missions"
used=$(grep -o '"missions": [0-9]*' "$tmp/j1.json" | grep -o '[0-9]*$')
[ "$(wc -l <"$tmp/j1.jsonl")" -eq "$used" ] || fail "the --out file holds other than the $used missions the test used"
for i in 1 2; do
  "$forager" smc "$t" --chart paper --shard $i/2 --max-missions $((used + 7)) --out "$tmp/shard$i.jsonl" >/dev/null 2>&1 || fail "shard $i/2 failed"
done
cat "$tmp/shard1.jsonl" "$tmp/shard2.jsonl" >"$tmp/merged.jsonl"
"$forager" smc "$t" --chart paper --out "$tmp/merged.jsonl" --json "$tmp/merged.json" >"$tmp/merged.txt" 2>/dev/null
cmp -s <(result "$tmp/j1.json") <(result "$tmp/merged.json") || fail "shards merged differ: $(diff <(result "$tmp/j1.json") <(result "$tmp/merged.json"))"
grep -q '"written": 0' "$tmp/merged.json" || fail "the merged shards' decision ran missions of its own"

# Interrupted (here: stopped by a cap, undecided, exit 3) and resumed: the same
# result, and the file holds the same missions in the same order.
"$forager" smc "$t" --chart paper --max-missions 25 --out "$tmp/resumed.jsonl" >"$tmp/capped.txt" 2>/dev/null
rc=$?
[ "$rc" -eq 3 ] && grep -q "undecided after 25 missions" "$tmp/capped.txt" || fail "a capped test exited $rc: $(cat "$tmp/capped.txt")"
printf '{"chart":"paper","seed":26,"dura' >>"$tmp/resumed.jsonl" # a line cut short by the interruption
"$forager" smc "$t" --chart paper --out "$tmp/resumed.jsonl" --json "$tmp/resumed.json" >/dev/null 2>"$tmp/resumed.err"
grep -q "25 read back" "$tmp/resumed.err" || fail "the resumed run did not read back 25 missions: $(cat "$tmp/resumed.err")"
cmp -s <(result "$tmp/j1.json" | grep -v read_back) <(result "$tmp/resumed.json") || fail "resumed differs: $(diff <(result "$tmp/j1.json") <(result "$tmp/resumed.json"))"
cmp -s <(lines "$tmp/j1.jsonl") <(lines "$tmp/resumed.jsonl") || fail "the resumed file differs from the uninterrupted one"

# Interrupted by Ctrl-C (SIGINT, once the run has written 40 missions): exit
# 130, a valid file, and the rerun resumes it to the uninterrupted result.
e='Pr[<=20](<> lost)'
"$forager" smc "$e" --chart paper --epsilon 0.04 --json "$tmp/whole.json" >"$tmp/whole.txt" 2>/dev/null || fail "the uninterrupted estimate failed"
"$forager" smc "$e" --chart paper --epsilon 0.04 --out "$tmp/int.jsonl" >"$tmp/int.txt" 2>/dev/null &
pid=$!
for _ in $(seq 1 600); do
  [ "$(cat "$tmp/int.jsonl" 2>/dev/null | wc -l)" -ge 40 ] && break
  sleep 0.05
done
kill -INT "$pid" 2>/dev/null
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "an interrupted estimate exited $rc, want 130: $(cat "$tmp/int.txt")"
grep -q "interrupted" "$tmp/int.txt" || fail "the interrupted estimate does not say so: $(cat "$tmp/int.txt")"
"$forager" smc "$e" --chart paper --epsilon 0.04 --out "$tmp/int.jsonl" --json "$tmp/int.json" >"$tmp/resumed.txt" 2>/dev/null || fail "the resumed estimate failed"
cmp -s "$tmp/whole.txt" "$tmp/resumed.txt" || fail "resumed after Ctrl-C: $(cat "$tmp/resumed.txt"), uninterrupted: $(cat "$tmp/whole.txt")"
[ "$(wc -l <"$tmp/int.jsonl")" -eq "$(grep -o '"missions": [0-9]*' "$tmp/whole.json" | grep -o '[0-9]*$')" ] || fail "the resumed file does not hold every mission once"

# The Monte Carlo missions are forager sweep's: the same lines, and forager report reads them.
"$forager" sweep --chart paper --seeds 1-$used --duration 60 --jobs 2 --out "$tmp/sweep.jsonl" 2>/dev/null || fail "sweep failed"
cmp -s <(lines "$tmp/j1.jsonl") <(lines "$tmp/sweep.jsonl") || fail "smc's missions are not the sweep's"
"$forager" report "$tmp/j1.jsonl" | grep -q "^paper: $used missions" || fail "forager report does not read smc's missions"

# An estimate: Okamoto's count, the exact and Wilson intervals.
"$forager" smc "$q" --chart paper --epsilon 0.2 --json "$tmp/est.json" >"$tmp/est.txt" 2>/dev/null || fail "estimate failed"
grep -q "Okamoto's bound: 47 missions" "$tmp/est.txt" || fail "Okamoto: $(cat "$tmp/est.txt")"
grep -q '"clopper_pearson"' "$tmp/est.json" && grep -q '"wilson"' "$tmp/est.json" || fail "estimate JSON: $(cat "$tmp/est.json")"

# Rare events over a space: the same estimate on any --jobs and from shards merged.
ce=(smc 'Pr[<=40](<> lost)' --chart paper --method ce-is --space "$root/spaces/paper-family.toml" --population 16 --levels 2 --samples 24)
"$forager" "${ce[@]}" --jobs 1 --out "$tmp/ce1.jsonl" --json "$tmp/ce1.json" >/dev/null 2>&1 || fail "ce-is --jobs 1 failed"
"$forager" "${ce[@]}" --jobs 2 --json "$tmp/ce2.json" >/dev/null 2>&1 || fail "ce-is --jobs 2 failed"
grep -vE '"(read_back|written)"' "$tmp/ce1.json" >"$tmp/ce1.result"
cmp -s "$tmp/ce1.result" <(result "$tmp/ce2.json") || fail "ce-is --jobs 1 and 2 differ"
for i in 1 2; do
  "$forager" "${ce[@]}" --shard $i/2 --out "$tmp/ce-shard$i.jsonl" >/dev/null 2>&1 || fail "ce-is shard $i/2 failed"
done
cat "$tmp/ce-shard1.jsonl" "$tmp/ce-shard2.jsonl" >"$tmp/ce-merged.jsonl"
"$forager" "${ce[@]}" --out "$tmp/ce-merged.jsonl" --json "$tmp/ce-merged.json" >/dev/null 2>&1 || fail "ce-is merged failed"
cmp -s "$tmp/ce1.result" <(result "$tmp/ce-merged.json") || fail "ce-is shards merged differ: $(diff "$tmp/ce1.result" <(result "$tmp/ce-merged.json"))"
grep -q '"written": 0' "$tmp/ce-merged.json" || fail "ce-is merged shards ran missions of their own"
# Another --seed does not read this run's missions as its own.
"$forager" smc 'Pr[<=40](<> lost)' --chart paper --method ce-is --space "$root/spaces/paper-family.toml" --population 16 --levels 1 --samples 8 --seed 2 --out "$tmp/ce1.jsonl" --json "$tmp/ce-seed2.json" >/dev/null 2>&1
grep -q '"read_back": 0' "$tmp/ce-seed2.json" || fail "--seed 2 read back --seed 1's missions"
echo "smc cli: ok"
