#!/usr/bin/env bash
# The layer check must catch an upward include: a copy of the folders with one
# core file that includes the simulator, and one that climbs out with "../".
set -euo pipefail
check=$(cd "$(dirname "$0")" && pwd)/layers_test.sh
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
for d in src/core src/options src/cli src/ev3 statecharts stats spec verify sim falsify smc bench tests; do mkdir -p "$tree/$d"; done
printf '#pragma once\n#include <vector>\n#include "core/params.hpp"\n#include "sim/world.hpp"\n' >"$tree/src/core/upward.hpp"
printf '#include "../sim/world.hpp"\n' >"$tree/statecharts/climb.cpp"
printf '#include "statecharts/charts.hpp"\n#include "sim/world.hpp"\n' >"$tree/sim/fine.cpp"
printf '#include "src/cli/commands.hpp"\n#include "tests/drive.hpp"\n' >"$tree/sim/by_path.cpp"
mkdir -p "$tree/tools"
printf 'int main() {}\n' >"$tree/tools/stray.cpp"
rc=0
out=$("$check" "$tree") || rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: expected exit 1, got $rc: $out"; exit 1; }
grep -qx 'src/core/upward.hpp:4: #include "sim/world.hpp": src/core may include only {core}, not sim (sim): .*' <<<"$out" ||
  { echo "FAIL: the upward include is not named with its file, line and rule: $out"; exit 1; }
grep -q '^statecharts/climb.cpp:1: #include "../sim/world.hpp": a relative path' <<<"$out" ||
  { echo "FAIL: the relative include is not named: $out"; exit 1; }
grep -q '^sim/by_path.cpp:1: #include "src/cli/commands.hpp": sim may include only' <<<"$out" ||
  { echo "FAIL: an include by path (src/...) is not named: $out"; exit 1; }
grep -q '^sim/by_path.cpp:2: #include "tests/drive.hpp": sim may include only' <<<"$out" ||
  { echo "FAIL: an include of the tests is not named: $out"; exit 1; }
grep -q '^tools/stray.cpp: in no layer of the rules' <<<"$out" ||
  { echo "FAIL: a source file outside every layer is not named: $out"; exit 1; }
[ "$(wc -l <<<"$out")" -eq 5 ] || { echo "FAIL: expected exactly the five broken places: $out"; exit 1; }
echo "layers self-test: the five broken places named, the allowed includes passed"
