#!/usr/bin/env bash
# The replay page's first paint (issue 16: < 1 s in Chromium on this machine):
# writes the default seed-1 20-minute mission's page and loads it RUNS times.
#   bench/replay_paint.sh FORAGER [RUNS]      (node modules: build/node/node_modules, ./setup.sh test)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 FORAGER [RUNS]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d /tmp/forager-paint.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$1" sim --seed 1 --html "$tmp/run.html" >/dev/null
node "$root/bench/replay_paint.mjs" "$root/build/node/node_modules" "$tmp/run.html" "${2:-10}"
