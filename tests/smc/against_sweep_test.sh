#!/usr/bin/env bash
# forager smc on real missions against a plain 2000-mission sweep, where the
# chance is about 5%: the paper's chart escaping within 90 s (5.5%).
#  - the estimate over the sweep's own seeds counts exactly what the sweep's
#    lines say (its missions are the sweep's: read back, and run afresh);
#  - Wald's test on other seeds decides a bound well above the sweep's rate
#    "holds" and one well below it "does not hold";
#  - an estimate on other seeds has the sweep's rate inside its exact interval.
#   tests/smc/against_sweep_test.sh FORAGER
set -u
forager=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
lines() { sed -E 's/"wall_s":[0-9.e+-]+/"wall_s":0/' "$@"; }

"$forager" sweep --chart paper --seeds 1-2000 --duration 90 --jobs 2 --out "$tmp/sweep.jsonl" 2>/dev/null || fail "the sweep failed"
k=$(grep -c '"kind":"escaped"' "$tmp/sweep.jsonl")
echo "sweep: $k of 2000 missions escaped within 90 s"
[ "$k" -ge 60 ] && [ "$k" -le 160 ] || fail "the sweep's rate ($k of 2000) is not about 5%: pick another query"

# Okamoto's epsilon 0.0304 at 95% is 1996 missions: seeds 1-1996, all in the sweep's file.
q='Pr[<=90](<> escaped)'
cp "$tmp/sweep.jsonl" "$tmp/resume.jsonl"
"$forager" smc "$q" --chart paper --epsilon 0.0304 --out "$tmp/resume.jsonl" --json "$tmp/est.json" >"$tmp/est.txt" 2>/dev/null || fail "estimate failed"
k1996=$(head -n 1996 "$tmp/sweep.jsonl" | grep -c '"kind":"escaped"')
grep -q "($k1996 of 1996 missions)" "$tmp/est.txt" || fail "the estimate over seeds 1-1996 is not the sweep's count $k1996: $(cat "$tmp/est.txt")"
grep -q '"written": 0' "$tmp/est.json" || fail "the estimate ran missions the sweep had"
# ... and run afresh, the first missions are the sweep's lines.
"$forager" smc "$q" --chart paper --epsilon 0.15 --out "$tmp/fresh.jsonl" >/dev/null 2>&1 || fail "a fresh estimate failed"
n=$(wc -l <"$tmp/fresh.jsonl")
cmp -s <(lines "$tmp/fresh.jsonl") <(head -n "$n" "$tmp/sweep.jsonl" | lines) || fail "smc's fresh missions are not the sweep's lines"

# Other seeds: the test's decisions on either side of the sweep's rate.
p=$(awk -v k="$k" 'BEGIN { printf "%.4f", k / 2000 }')
above=$(awk -v p="$p" 'BEGIN { printf "%.4f", 2.5 * p }') # its indifference region [1.25p, 3.75p] lies above p
below=$(awk -v p="$p" 'BEGIN { printf "%.4f", 0.4 * p }') # [0.2p, 0.6p] lies below p
"$forager" smc "$q <= $above" --chart paper --seed 100001 >"$tmp/above.txt" 2>/dev/null
rc=$?
[ "$rc" -eq 0 ] && grep -q ": holds" "$tmp/above.txt" || fail "'<= $above' (rate $p): exit $rc, $(cat "$tmp/above.txt")"
"$forager" smc "$q <= $below" --chart paper --seed 100001 >"$tmp/below.txt" 2>/dev/null
rc=$?
[ "$rc" -eq 1 ] && grep -q ": does not hold" "$tmp/below.txt" || fail "'<= $below' (rate $p): exit $rc, $(cat "$tmp/below.txt")"
"$forager" smc "$q >= $below" --chart paper --seed 100001 >"$tmp/atleast.txt" 2>/dev/null
rc=$?
[ "$rc" -eq 0 ] && grep -q ": holds" "$tmp/atleast.txt" || fail "'>= $below' (rate $p): exit $rc, $(cat "$tmp/atleast.txt")"
# An estimate on other seeds: the sweep's rate within its exact interval.
"$forager" smc "$q" --chart paper --seed 100001 --epsilon 0.03 --json "$tmp/other.json" >"$tmp/other.txt" 2>/dev/null || fail "estimate on other seeds failed"
read -r lo hi < <(tr -d ' \n' <"$tmp/other.json" | sed -E 's/.*"clopper_pearson":\[([^],]*),([^]]*)\].*/\1 \2/')
awk -v p="$p" -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(lo <= p && p <= hi) }' || fail "the sweep's rate $p is outside the estimate's [$lo, $hi]: $(cat "$tmp/other.txt")"
echo "smc against the sweep: rate $p; $(head -1 "$tmp/above.txt"); $(head -1 "$tmp/below.txt"); $(head -1 "$tmp/other.txt")"
