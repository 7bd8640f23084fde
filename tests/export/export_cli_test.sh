#!/usr/bin/env bash
# forager export as a user meets it: both formats to stdout and to -o; an
# unknown or missing --format, an unknown chart and an unwritable -o exit 2
# with one line on stderr and write nothing (an old file stays as it was);
# the same command prints the same bytes twice.
# Usage: export_cli_test.sh FORAGER
set -u
forager=$1
tmp=$(mktemp -d /tmp/forager-export-cli.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# usage ARGS...: exit 2, one line on stderr starting 'forager: error: ', nothing on stdout.
usage() {
  timeout 20 "$forager" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "forager $* exited $rc, want 2"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "forager $*: stderr is not one line: $(cat "$tmp/err")"
  [ ! -s "$tmp/out" ] || fail "forager $*: wrote to stdout"
  grep -q '^forager: error: ' "$tmp/err" || fail "forager $*: message does not start with 'forager: error:'"
}

"$forager" export --help | grep -q scxml || fail "export --help does not name scxml"
echo old >"$tmp/old.scxml"
usage export --chart paper --format svg -o "$tmp/old.scxml"
grep -q svg "$tmp/err" || fail "unknown format not named: $(cat "$tmp/err")"
[ "$(cat "$tmp/old.scxml")" = old ] || fail "a refused export touched the old file"
usage export --chart paper
usage export --chart nope --format scxml
usage export --chart paper --format mermaid -o "$tmp/no/such/dir/x.mmd"
[ ! -e "$tmp/no" ] || fail "a failed write left something behind"

for format in scxml mermaid; do
  "$forager" export --chart fixed --exit-home edge-follow --format $format -o "$tmp/a.$format" || fail "export $format -o"
  "$forager" export --chart fixed --exit-home edge-follow --format $format >"$tmp/b.$format" || fail "export $format to stdout"
  cmp -s "$tmp/a.$format" "$tmp/b.$format" || fail "$format: -o and stdout differ"
done
grep -q '<scxml xmlns="http://www.w3.org/2005/07/scxml" version="1.0" datamodel="ecmascript" name="fixed"' "$tmp/a.scxml" ||
  fail "no SCXML root"
grep -q '<state id="ExitHome" initial="ExitHome.Backoff">' "$tmp/a.scxml" || fail "no ExitHome state in the SCXML"
grep -q '^stateDiagram-v2$' "$tmp/a.mermaid" || fail "no stateDiagram-v2"
ls "$tmp" | grep -q '\.tmp$' && fail "temporary file left behind"
echo "export cli: ok"
