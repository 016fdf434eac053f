#!/usr/bin/env bash
# A column that column.sh ended at its last chunk without a stationary verdict is a miss, not a
# result (registration item 7): collect.sh gives it that status and no marks, and
# columns_table.sh says so. Made up from the committed a23h20 column with its verdict set to
# "relaxing"; the stationary column itself keeps its marks.
#   column_miss.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$tmp/bench"
cp -r "$repo/bench/validation" "$tmp/bench/validation"
cp "$repo/bench/lib.sh" "$repo/bench/resume.sh" "$tmp/bench/"  # collect.sh's write_whole
bash "$tmp/bench/validation/collect.sh" "$tmp/before.json"
[ "$(jq -r '.[] | select(.name == "a23h20") | .status + " " + .lambda_yy.mark' "$tmp/before.json")" = "finished ✓" ] ||
  fail "the stationary a23h20 should be finished with its marks"
v=$tmp/bench/validation/logs/columns/a23h20/verdict.json
jq '.verdict = "relaxing" | .vx.drift = 0.05' "$v" > "$v.new" && mv "$v.new" "$v"
bash "$tmp/bench/validation/collect.sh" "$tmp/after.json"
row=$(jq -c '.[] | select(.name == "a23h20")' "$tmp/after.json")
[[ $(jq -r .status <<< "$row") == "finished, not stationary: a miss"* ]] || fail "status: $(jq -r .status <<< "$row")"
for q in phi_bulk vx gammadot I u2x u2y u2z lambda_yy; do
  [ "$(jq -r ".$q.mark" <<< "$row")" = "–" ] || fail "$q marked $(jq -r ".$q.mark" <<< "$row") in a column that is no result"
done
table=$(bash "$tmp/bench/validation/columns_table.sh" "$tmp/after.json")
grep -q '(`a23h20`): \*\*a miss: not stationary\*\* after 8000000 steps' <<< "$table" || fail "the table does not say the miss"
grep -q 'stationary after' <<< "$(grep 'a23h20' <<< "$table")" && fail "the table calls the miss stationary"
echo "column_miss.sh: a column without a stationary verdict is a miss without marks"
