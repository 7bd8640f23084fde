#!/usr/bin/env bash
# The requirements matrix in docs/verification.md is what `forager
# requirements` prints now: the block between "<!-- forager requirements -->"
# and "<!-- end forager requirements -->", so a changed requirement or verdict
# cannot leave a stale table behind.
# Usage: requirements_doc_test.sh FORAGER DOC.md
set -uo pipefail
forager=$1 doc=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d /tmp/forager-reqdoc.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
awk '/^<!-- end forager requirements -->$/ { inside = 0 } inside { print } /^<!-- forager requirements -->$/ { inside = 1; seen = 1 }
     END { if (!seen) exit 1 }' "$doc" >"$tmp/doc.md" || fail "$doc: no block marked <!-- forager requirements -->"
"$forager" requirements >"$tmp/now.md" || fail "forager requirements failed"
diff -u "$tmp/now.md" "$tmp/doc.md" >"$tmp/diff" || fail "$doc: the requirements matrix is not the current one (regenerate it):
$(head -n 20 "$tmp/diff")"
rows=$(grep -c '^| `' "$tmp/now.md")
echo "$doc: the requirements matrix ($rows requirements) equals forager requirements"
