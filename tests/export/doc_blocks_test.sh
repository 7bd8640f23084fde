#!/usr/bin/env bash
# The Mermaid charts in the docs are the current export: every ```mermaid block
# right after a line "<!-- forager export ... -->" must equal what that
# command prints now, so a changed table cannot leave a stale drawing behind.
# Usage: doc_blocks_test.sh FORAGER FILE.md...
set -uo pipefail
forager=$1
shift
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d /tmp/forager-blocks.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
for doc in "$@"; do
  # One file per marked block: its command on the first line, then its body.
  awk -v dir="$tmp" '
    /^<!-- forager export .* -->$/ { cmd = $0; sub(/^<!-- forager /, "", cmd); sub(/ -->$/, "", cmd); want = 1; next }
    want && /^```mermaid$/ { n++; f = dir "/block" n; print cmd > f; inside = 1; want = 0; next }
    inside && /^```$/ { inside = 0; close(f); next }
    inside { print > f; next }
    { want = 0 }
  ' "$doc"
  blocks=$(find "$tmp" -name 'block*' | wc -l)
  [ "$blocks" -gt 0 ] || fail "$doc: no Mermaid block marked <!-- forager export ... -->"
  for b in "$tmp"/block*; do
    read -r -a args <"$b"
    tail -n +2 "$b" >"$tmp/doc.mmd"
    "$forager" "${args[@]}" >"$tmp/now.mmd" || fail "$doc: forager ${args[*]} failed"
    diff -u "$tmp/now.mmd" "$tmp/doc.mmd" >"$tmp/diff" ||
      fail "$doc: the block after <!-- forager ${args[*]} --> is not the current export (regenerate it):
$(head -n 20 "$tmp/diff")"
    rm -f "$b"
  done
  echo "$doc: $blocks Mermaid blocks equal the current export"
done
