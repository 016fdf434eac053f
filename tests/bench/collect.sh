#!/usr/bin/env bash
# bench/validation/collect.sh writes its OUT whole or not at all: a write that fails part way (a
# file size limit plays a full disk) leaves the previous OUT as it was and no OUT.part; an OUT
# that is one of results.json's own inputs (paper.json, a column's verdict.json) or a folder is
# refused and left as it was; the OUT it writes is the committed results.json, byte for byte.
#   collect.sh REPO
set -euo pipefail
repo=$1
tool=$repo/bench/validation/collect.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# a write cut short: the previous file stays (the committed results.json is ~50 kB; 8 kB allowed)
echo '{"previous": true}' > "$tmp/out.json"
if (ulimit -f 8; bash "$tool" "$tmp/out.json") 2> "$tmp/err"; then fail "a cut-short write ended with exit 0"; fi
[ "$(cat "$tmp/out.json")" = '{"previous": true}' ] || fail "the previous OUT was replaced by a cut-short write"
[ ! -e "$tmp/out.json.part" ] || fail "OUT.part left behind"

# OUT among its inputs, or a folder: refused, naming OUT, and nothing written
for bad in "$repo/bench/validation/paper.json" "$repo/bench/validation/logs/columns/a21h40/verdict.json"; do
  [ -f "$bad" ] || fail "test needs $bad"
  before=$(sha256sum < "$bad")
  if bash "$tool" "$bad" 2> "$tmp/err"; then fail "OUT $bad accepted"; fi
  grep -q "one of the files results.json is made of" "$tmp/err" || fail "no message for $bad: $(cat "$tmp/err")"
  [ "$(sha256sum < "$bad")" = "$before" ] || fail "$bad changed"
done
if bash "$tool" "$tmp" 2> "$tmp/err"; then fail "a folder accepted as OUT"; fi
grep -q "is a folder" "$tmp/err" || fail "no message for a folder: $(cat "$tmp/err")"

# and a whole write is the committed file
bash "$tool" "$tmp/whole.json"
cmp "$tmp/whole.json" "$repo/bench/validation/results.json" || fail "OUT differs from the committed results.json"
[ ! -e "$tmp/whole.json.part" ] || fail "OUT.part left after a whole write"
echo "collect.sh: OUT whole or unchanged, inputs never replaced"
