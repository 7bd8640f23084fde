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
statecharts     core statecharts
verify          core verify
sim             core statecharts sim
src/cli         core options statecharts verify sim cli
src/ev3         core options statecharts ev3
bench           core options statecharts verify sim ev3
tests           core options statecharts verify sim cli ev3
'
# An include's first component -> the folder it lives in.
declare -A home=([core]=src/core [options]=src/options [statecharts]=statecharts [verify]=verify
                 [sim]=sim [cli]=src/cli [ev3]=src/ev3)

broken=0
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
      echo "$file:$line: #include \"$target\": $folder may include only {${allowed// /, }}, not $first (${home[$first]}): the layers run core < options | statecharts < verify | sim < cli | ev3 | bench (docs/architecture.md)"
      broken=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include' --include='*.hpp' --include='*.cpp' --include='*.h' "$folder" || true)
done <<<"$rules"
[ "$broken" -eq 0 ] && echo "layers: every #include points down"
exit "$broken"
