#!/usr/bin/python3
# forager's Clopper-Pearson intervals (stats/binomial.cpp, Boost.Math) against
# an independent implementation: scipy.stats.binomtest(k, n).proportion_ci(
# confidence, method="exact"), Debian's python3-scipy. They must agree to 1e-9.
import subprocess
import sys

import warnings

from scipy.stats import binomtest

warnings.simplefilter("ignore", RuntimeWarning)  # scipy 1.10 warns on its own pdf at p = 0 or 1

printer = sys.argv[1]
cases = []
for n in (1, 2, 10, 57, 200, 1000, 2000, 18445):
    for k in sorted({0, 1, 2, n // 20, n // 2, n - 1, n}):
        if 0 <= k <= n:
            for confidence in (0.9, 0.95, 0.99):
                cases.append((k, n, confidence))
text = "".join(f"{k} {n} {c}\n" for k, n, c in cases)
out = subprocess.run([printer], input=text, capture_output=True, text=True, check=True).stdout.split("\n")
worst = 0.0
for line, (k, n, c) in zip(out, cases):
    fk, fn, fc, lo, hi = line.split()
    ci = binomtest(k, n).proportion_ci(confidence_level=c, method="exact")
    for ours, theirs in ((float(lo), ci.low), (float(hi), ci.high)):
        worst = max(worst, abs(ours - theirs))
        if abs(ours - theirs) > 1e-9:
            sys.exit(f"k={k} n={n} confidence={c}: forager [{lo}, {hi}], scipy [{ci.low!r}, {ci.high!r}]")
print(f"{len(cases)} intervals agree with scipy's to {worst:.1e}")
