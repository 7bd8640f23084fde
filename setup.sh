#!/usr/bin/env bash
# forager set-up: installs the Debian packages the project needs (only those
# missing), configures and builds, then runs the main job or every test.
#   ./setup.sh run    set up, then the main job on built-in defaults
#   ./setup.sh test   set up, then every test (CTest, release build)
#   ./setup.sh        set up only
set -euo pipefail
cd "$(dirname "$0")"

# Every tool a test runs is here or in a minimal Debian 12 (universal-ctags:
# style.function_length; file: ev3.package; clang: the fuzz build; iproute2's
# ss: slurm.cluster's free ports; python3-scipy: smc.scipy_intervals).
packages=(
  cmake ninja-build g++ git
  libboost-dev libbox2d-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libgtest-dev
  graphviz spin universal-ctags file
  crossbuild-essential-armel qemu-user
  clang libclang-rt-14-dev
  chromium
  qt6-scxml-dev
  slurm-wlm munge iproute2
  python3-scipy
)
# Node.js runs the browser tests (tests/browser); Debian's npm brings it where
# the machine has none of its own.
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake --preset release >/dev/null
cmake --build --preset release

case "${1:-}" in
  run)
    bin=build/release/forager
    out=build/release/out
    mkdir -p "$out"
    for chart in paper fixed; do
      "$bin" summary --chart "$chart"
      "$bin" dot --chart "$chart" -o "$out/$chart.dot"
      dot -Tsvg "$out/$chart.dot" -o "$out/$chart.svg"
      echo "drawing: $out/$chart.dot, $out/$chart.svg"
      echo
    done
    # The check of both charts: exit 1 means violations were found (paper's are expected).
    for chart in paper fixed; do
      rc=0
      "$bin" check --chart "$chart" --traces 1 --json "$out/check-$chart.json" \
        --trace-dir "$out/traces-$chart" || rc=$?
      [ "$rc" -le 1 ] || exit "$rc"
      "$bin" check --chart "$chart" --promela "$out/$chart.pml" >/dev/null
      echo "check: '$chart' exit $rc; report $out/check-$chart.json, traces $out/traces-$chart/, Promela $out/$chart.pml"
      echo
    done
    # The default mission (scenarios/default.toml) in the Box2D arena, with its trace.
    "$bin" sim --chart fixed --scenario scenarios/default.toml --trace "$out/sim-fixed.csv" --json "$out/sim-fixed.json"
    echo "mission: trace $out/sim-fixed.csv, report $out/sim-fixed.json"
    ;;
  test)
    # The browser tests' npm packages (tests/browser/package-lock.json), in the
    # build folder; installed again only when the lock file changes.
    node_dir=build/node
    # The stamp is the lock a finished install came from.
    if ! cmp -s tests/browser/package-lock.json "$node_dir/installed.lock"; then
      mkdir -p "$node_dir"
      cp tests/browser/package.json tests/browser/package-lock.json "$node_dir/"
      echo "setup: installing the browser tests' npm packages into $node_dir"
      (cd "$node_dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
      cp tests/browser/package-lock.json "$node_dir/installed.lock"
    fi
    ctest --preset release
    ;;
  "") ;;
  *)
    echo "usage: ./setup.sh [run|test]" >&2
    exit 2
    ;;
esac
