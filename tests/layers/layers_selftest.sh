#!/usr/bin/env bash
# The layer check must catch an upward include: a copy of the folders with one
# core file that includes the simulator, and one that climbs out with "../".
set -euo pipefail
check=$(cd "$(dirname "$0")" && pwd)/layers_test.sh
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
for d in src/core src/options src/cli src/ev3 statecharts verify sim bench tests; do mkdir -p "$tree/$d"; done
printf '#pragma once\n#include <vector>\n#include "core/params.hpp"\n#include "sim/world.hpp"\n' >"$tree/src/core/upward.hpp"
printf '#include "../sim/world.hpp"\n' >"$tree/statecharts/climb.cpp"
printf '#include "statecharts/charts.hpp"\n#include "sim/world.hpp"\n' >"$tree/sim/fine.cpp"
rc=0
out=$("$check" "$tree") || rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: expected exit 1, got $rc: $out"; exit 1; }
grep -qx 'src/core/upward.hpp:4: #include "sim/world.hpp": src/core may include only {core}, not sim (sim): .*' <<<"$out" ||
  { echo "FAIL: the upward include is not named with its file, line and rule: $out"; exit 1; }
grep -q '^statecharts/climb.cpp:1: #include "../sim/world.hpp": a relative path' <<<"$out" ||
  { echo "FAIL: the relative include is not named: $out"; exit 1; }
[ "$(wc -l <<<"$out")" -eq 2 ] || { echo "FAIL: expected exactly the two broken includes: $out"; exit 1; }
echo "layers self-test: both broken includes named, the allowed ones passed"
