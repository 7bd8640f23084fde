#!/usr/bin/env bash
# forager export --format mermaid, parsed and rendered by the npm package
# mermaid in headless Chromium, for every chart and exit mode: a parse or
# render error fails, and the SVG must show every state of `forager summary`.
# Usage: mermaid_render_test.sh FORAGER NODE_MODULES
set -uo pipefail
forager=$1 modules=$2
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -d "$modules/mermaid" ] && [ -d "$modules/playwright-core" ] ||
  fail "no mermaid and playwright-core in $modules: run ./setup.sh test"
command -v chromium >/dev/null || fail "chromium is not installed: run ./setup.sh test"
command -v node >/dev/null || fail "node is not installed: run ./setup.sh test"
tmp=$(mktemp -d /tmp/forager-mermaid.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
for chart in paper fixed fixed-v1; do
  for exit_home in backoff-turn edge-follow; do
    name=$chart-$exit_home
    "$forager" export --chart "$chart" --exit-home "$exit_home" --format mermaid -o "$tmp/$name.mmd" || fail "forager export $name"
    timeout 120 node "$here/mermaid_render.mjs" "$modules" "$tmp/$name.mmd" "$tmp/$name.svg" "$tmp/profile-$name" ||
      fail "mermaid could not render $name"
    grep -q "Syntax error" "$tmp/$name.svg" && fail "$name: mermaid drew a syntax error"
    # Every state name, as forager summary lists them, is a label in the SVG.
    "$forager" summary --chart "$chart" --exit-home "$exit_home" |
      sed -n '/^states/,/^rows:/p' | sed '1d;$d' | sed 's/\[.*//; s/[* ]//g' | sort -u >"$tmp/$name.names"
    [ -s "$tmp/$name.names" ] || fail "$name: no state names from forager summary"
    while read -r state; do
      grep -q ">$state<" "$tmp/$name.svg" || fail "$name: the SVG does not show state $state"
    done <"$tmp/$name.names"
    echo "$name: rendered, $(wc -l <"$tmp/$name.names") state names shown"
  done
done
echo "mermaid render: ok"
