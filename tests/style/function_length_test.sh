#!/usr/bin/env bash
# Every function in src/, statecharts/, verify/, sim/ and falsify/ is at most 60 lines
# (tests and benches may be longer where a table or a scenario is clearer
# whole). Measured with Universal Ctags: from a function's first line to its
# last, both included.
#   tests/style/function_length_test.sh [SOURCE_ROOT] [LIMIT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
limit=${2:-60}
cd "$root"
command -v ctags >/dev/null || { echo "function length: ctags not found (Debian: universal-ctags; setup.sh installs it)"; exit 2; }
ctags --version | grep -q 'Universal Ctags' || { echo "function length: needs Universal Ctags, found: $(ctags --version | head -1)"; exit 2; }

listing=$(ctags -x --_xformat='%F %n %e %N' --kinds-c++=f --fields=+ne --languages=C++ -R src statecharts verify sim falsify)
[ -n "$listing" ] || { echo "function length: ctags listed no function"; exit 2; }
long=$(awk -v limit="$limit" '$3 != "" { n = $3 - $2 + 1; if (n > limit) printf "%s:%s: %s is %d lines (at most %d)\n", $1, $2, $4, n, limit }' <<<"$listing")
count=$(wc -l <<<"$listing")
if [ -n "$long" ]; then
  echo "$long"
  exit 1
fi
longest=$(awk '$3 != "" { n = $3 - $2 + 1; if (n > m) { m = n; w = $1 ":" $2 " " $4 } } END { print m " lines: " w }' <<<"$listing")
echo "function length: $count functions, all at most $limit lines (longest $longest)"
