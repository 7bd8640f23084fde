#!/usr/bin/env bash
# Behaviour stays byte-identical: the outputs of tests/identical/outputs.sh
# (traces, check reports, Promela, DOT, sweep lines, pictures) against the
# SHA-256 manifest of the last deliberate behaviour change.
#   tests/identical/identical_test.sh BIN WORKDIR           compare
#   tests/identical/identical_test.sh BIN WORKDIR --bless   rewrite the manifest (a deliberate change: say why in the commit)
# The manifest is of a Release build (CMakePresets.json "release").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
work=$2
manifest=$here/manifest.sha256
"$here/outputs.sh" "$bin" "$work/out"
(cd "$work/out" && find . -type f | LC_ALL=C sort | xargs sha256sum) >"$work/now.sha256"
if [ "${3:-}" = --bless ]; then
  cp "$work/now.sha256" "$manifest"
  echo "identical: wrote $manifest ($(wc -l <"$manifest") files)"
  exit 0
fi
if ! diff -u "$manifest" "$work/now.sha256" >"$work/diff.txt"; then
  echo "identical: these outputs changed (- manifest, + now; the files are in $work/out):"
  grep -E '^[-+][0-9a-f]' "$work/diff.txt" | head -40
  exit 1
fi
echo "identical: $(wc -l <"$manifest") outputs byte-identical to the manifest"
