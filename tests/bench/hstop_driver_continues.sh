#!/usr/bin/env bash
# bench/hstop_driver.sh CONTINUE=undecided continues a pile whose first run was undecided, from
# its end state (tau counting on from the first run), and leaves a pile that flowed or stopped
# alone; a CONTINUE it does not know is refused, as are an angle, heights and times that are no
# numbers in decimals within their bounds.
#   hstop_driver_continues.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp CHUTECORR_BUILD=$build BASES=authors
folder=$tmp/bench/hstop_driver
fail() { echo "FAIL: $*"; exit 1; }
driver() { bash "$repo/bench/hstop_driver.sh" 25 4 "$@" > "$tmp/out" 2>&1 || fail "driver: $(cat "$tmp/out")"; }
driver 2 2  # 2 tau0: the verdict's window is not full, so the outcome is undecided
[ "$(awk '$1 == "authors" { print $9 }' "$folder/t25.tsv")" = undecided ] || fail "first run: $(cat "$folder/t25.tsv")"
CONTINUE=undecided driver 1 1
row=$(awk '$1 == "authors" && $2 == 4' "$folder/t25_continued.tsv")
[ "$(cut -f5 <<< "$row")" = 3 ] || fail "continued row '$row': tau not 2 + 1"
# a pile that flowed is not continued
sed -i 's/undecided$/flows/' "$folder/t25.tsv"
rm "$folder/t25_continued.tsv" "$folder/authors_h4_c.log"
CONTINUE=undecided driver 1 1
[ "$(wc -l < "$folder/t25_continued.tsv")" = 1 ] && [ ! -f "$folder/authors_h4_c.log" ] ||
  fail "a pile that flowed was continued: $(cat "$folder/t25_continued.tsv")"
if CONTINUE=yes bash "$repo/bench/hstop_driver.sh" 25 4 1 1 > "$tmp/out" 2>&1; then fail "CONTINUE=yes accepted"; fi
grep -q "CONTINUE must be 0, 1 or undecided, got yes" "$tmp/out" || fail "CONTINUE=yes: $(cat "$tmp/out")"
# the numbers become file names and step counts: LIMIT_TAU abc ran the piles 0 steps and filed
# them as undecided, exit 0; THETA abc and LIMIT_TAU -1 ended in exit 1, the cause only in a log
for bad in "THETA abc 4 1 1" "THETA 90 4 1 1" "H 25 xyz 1 1" "H 25 0 1 1" "LIMIT_TAU 25 4 abc 1" \
  "LIMIT_TAU 25 4 -1 1" "LIMIT_TAU 25 4 1e3 1" "MIN_TAU 25 4 1 abc"; do
  read -r label args <<< "$bad"
  if bash "$repo/bench/hstop_driver.sh" $args > "$tmp/out" 2>&1; then fail "$label ($args) taken"; fi
  grep -q "$label must be a number in decimals" "$tmp/out" || fail "$label ($args): $(cat "$tmp/out")"
done
if bash "$repo/bench/hstop_driver.sh" 25 4 1 2 > "$tmp/out" 2>&1; then fail "MIN_TAU above LIMIT_TAU taken"; fi
grep -q "MIN_TAU 2 must not exceed LIMIT_TAU 1" "$tmp/out" || fail "MIN_TAU 2: $(cat "$tmp/out")"
[ -e "$folder/tabc.tsv" ] && fail "THETA abc made its table"
echo "PASS: the undecided pile went on from 2 to 3 tau0; a flowing one was left alone; CONTINUE=yes refused"
