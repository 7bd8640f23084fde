#!/usr/bin/env bash
# The layers of forager (docs/architecture.md): a folder may include only the
# folders its row names, so every dependency points down. Reads every
# #include of every source file and fails naming the file, the line and the
# rule it breaks.
#   tests/layers/layers_test.sh [SOURCE_ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root"

# folder        what its files may include (by the include's first component)
rules='
src/core        core
src/options     core options
stats           stats
statecharts     core statecharts
spec            core spec
verify          core spec verify
sim             core statecharts stats spec sim
falsify         core statecharts spec verify sim falsify
smc             core statecharts stats spec sim falsify smc
src/cli         core options statecharts spec verify stats sim falsify smc cli
src/ev3         core options statecharts spec ev3
bench           core options statecharts spec verify stats sim falsify smc ev3 bench
tests           core options statecharts spec verify stats sim falsify smc cli ev3 tests
'
# An include's first component -> the folder it lives in.
# "src/..." is no layer: include by layer (core/..., cli/...), never by path.
declare -A home=([core]=src/core [options]=src/options [statecharts]=statecharts [spec]=spec [verify]=verify
                 [stats]=stats [sim]=sim [falsify]=falsify [smc]=smc [cli]=src/cli [ev3]=src/ev3 [bench]=bench [tests]=tests [src]=src)

broken=0
# Every source file belongs to a folder the rules name.
folders=$(awk 'NF { print $1 }' <<<"$rules")
while read -r file; do
  owned=0
  for f in $folders; do [[ $file == "$f"/* ]] && owned=1; done
  [ "$owned" -eq 1 ] || { echo "$file: in no layer of the rules (add its folder to $0 and docs/architecture.md)"; broken=1; }
done < <(find . -path ./build -prune -o -path ./.git -prune -o \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sed 's|^\./||' | LC_ALL=C sort)

while read -r folder allowed; do
  [ -n "$folder" ] || continue
  [ -d "$folder" ] || { echo "layers: no folder '$folder' (fix the rules in $0)"; exit 2; }
  while IFS=: read -r file line text; do
    [[ $text =~ include[[:space:]]*[\"\<]([^\">]*) ]] || continue
    target=${BASH_REMATCH[1]}
    first=${target%%/*}
    if [[ $target == *../* ]]; then
      echo "$file:$line: #include \"$target\": a relative path climbs out of the folder; include by layer (core/..., sim/...)"
      broken=1
      continue
    fi
    [ "$first" != "$target" ] || continue # a file beside this one, or a library's
    [ -n "${home[$first]:-}" ] || continue # a third-party header (boost/..., box2d/...)
    if [[ " $allowed " != *" $first "* ]]; then
      echo "$file:$line: #include \"$target\": $folder may include only {${allowed// /, }}, not $first (${home[$first]}): the layers run core < options | statecharts | stats | spec < verify | sim < falsify < smc < cli | ev3 | bench (docs/architecture.md)"
      broken=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include' --include='*.hpp' --include='*.cpp' --include='*.h' "$folder" || true)
done <<<"$rules"
[ "$broken" -eq 0 ] && echo "layers: every #include points down"
exit "$broken"
