#!/usr/bin/env bash
# "Written whole or not at all" (src/core/atomic_file.hpp) over a file that is
# already there: every command that writes a file is run where no write can
# succeed (ulimit -f 0: a file may be created but not grow), over an old file
# of that name. The old content must stay, no temporary may be left, and the
# command must say which file it could not write and exit 2.
#   atomic_write_test.sh FORAGER
set -u
forager=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
old="old content, must survive"

# A sweep file for `report` and a trace for `replay`, written without a limit.
"$forager" sweep --seeds 1-1 --duration 5 --jobs 1 --out "$tmp/in.jsonl" 2>/dev/null || fail "sweep for the inputs"
"$forager" sim --duration 2 --trace "$tmp/in.csv" >/dev/null || fail "sim for the inputs"

# full TARGET... -- ARGS...: runs forager ARGS under the limit, with every
# TARGET already holding $old. SIGXFSZ is ignored (as the parent leaves it to
# the child), so the failing write returns EFBIG to forager instead of killing
# it; stderr comes back through a pipe, which the limit does not cover.
full() {
  local targets=() f
  while [ "$1" != -- ]; do targets+=("$1"); shift; done
  shift
  rm -rf "$tmp/w"
  mkdir -p "$tmp/w/t"
  for f in "${targets[@]}"; do printf '%s\n' "$old" >"$f"; done
  local before
  before=$(ls -AR "$tmp/w")
  rc=0
  err=$( (trap '' XFSZ; ulimit -f 0; exec "$forager" "$@" 2>&1 >/dev/null) ) || rc=$?
  [ "$rc" -eq 2 ] || fail "forager $* exited $rc under ulimit -f 0, want 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "forager $*: stderr is not one line: $err"
  case "$err" in
    "forager: error: cannot write "*"'$tmp/w/"*) ;;
    *) fail "forager $*: the message does not name the file it could not write: $err" ;;
  esac
  for f in "${targets[@]}"; do
    [ "$(cat "$f")" = "$old" ] || fail "forager $*: $f lost its old content: $(head -c 200 "$f")"
  done
  [ "$(ls -AR "$tmp/w")" = "$before" ] || fail "forager $*: left behind: $(ls -AR "$tmp/w" | tr '\n' ' ')"
}

w=$tmp/w
# As a user meets the limit, SIGXFSZ left at its default: forager must still
# fail with its message and clean up, not be killed by the signal.
mkdir -p "$w"
printf '%s\n' "$old" >"$w/u.dot"
rc=0
err=$( (ulimit -f 0; exec "$forager" dot --chart paper -o "$w/u.dot" 2>&1 >/dev/null) ) || rc=$?
[ "$rc" -eq 2 ] || fail "under ulimit -f 0 with SIGXFSZ at its default, forager dot exited $rc, want 2 ($err)"
[ "$err" = "forager: error: cannot write '$w/u.dot': File too large" ] || fail "unexpected message: $err"
[ "$(cat "$w/u.dot")" = "$old" ] && [ ! -e "$w/u.dot.tmp" ] || fail "forager dot under the limit left $(ls -A "$w")"

full "$w/p.dot" -- dot --chart paper -o "$w/p.dot"
full "$w/c.json" -- check --chart fixed --json "$w/c.json"
full "$w/c.pml" -- check --chart fixed --promela "$w/c.pml"
# (an old trace of the same name is removed on purpose: it would read as a
# finding of this run; the folder must stay empty)
full -- check --chart paper --trace-dir "$w/t"
full "$w/m.csv" -- sim --duration 2 --trace "$w/m.csv"
full "$w/m.json" -- sim --duration 2 --json "$w/m.json"
full "$w/m.svg" -- sim --duration 2 --svg "$w/m.svg"
full "$w/m.html" -- sim --duration 2 --html "$w/m.html"
# Several outputs: the first that fails stops the rest; none is half-written.
full "$w/m.csv" "$w/m.json" "$w/m.svg" -- sim --duration 2 --trace "$w/m.csv" --json "$w/m.json" --svg "$w/m.svg"
full "$w/r.html" -- replay "$tmp/in.csv" --html "$w/r.html"
full "$w/s.md" -- report "$tmp/in.jsonl" --md "$w/s.md"
full "$w/s.svg" -- report "$tmp/in.jsonl" --svg "$w/s.svg"

echo "ok: a failed write over an existing file keeps it, leaves no temporary and exits 2"
