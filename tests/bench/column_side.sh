#!/usr/bin/env bash
# bench/validation/column.sh on a larger base and a thinner pile (Appendix B's size test,
# docs/validation.md): SIDE=40 H=10 makes a 40 d x 40 d fill of 4 x 4689 grains (registration
# item 2's N = 289 + 440 h per 20 d x 20 d, the base counted) on 2 x 4 tiles of the authors'
# 20 d x 10 d base, and measures the layer at z = 6 with the lags asked for. A SIDE that is no
# whole number of 20 d squares, an H without a registered count, and chunk sizes that are no whole
# numbers of steps (CHUNK=1e6) or do not fit (MEASURE not below CHUNK) are refused before the run
# folder is made.
#   column_side.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp CHUTECORR_BUILD=$build CHUNK=400 MEASURE=200 RESTART_EVERY=200 MAXCHUNKS=1
fail() { echo "FAIL: $*"; exit 1; }
column() { bash "$repo/bench/validation/column.sh" "$@"; }
for bad in 30 0 abc 40.0 -40 020; do
  if SIDE=$bad column tbad 23 10 rheology > "$tmp/bad.out" 2>&1; then fail "SIDE '$bad' was taken"; fi
  grep -q "SIDE must be a multiple of 20" "$tmp/bad.out" || fail "SIDE '$bad': $(cat "$tmp/bad.out")"
done
# sizes of the chunks: CHUNK=1e6 was bash's arithmetic error inside one command, after which
# column.sh ran replica 0 alone, wrote "column tbad finished" and ended with exit 0
for bad in CHUNK=1e6 CHUNK=0 MEASURE=400 MEASURE=0 MAXCHUNKS=0 MAXCHUNKS=12x RESTART_EVERY=-1; do
  if env "$bad" bash "$repo/bench/validation/column.sh" tbad 23 10 rheology > "$tmp/bad.out" 2>&1; then
    fail "$bad was taken"; fi
  grep -q "${bad%%=*} must be a whole number" "$tmp/bad.out" || fail "$bad: $(cat "$tmp/bad.out")"
done
# NP, a word: the test of it failed, and the column ran on one rank without a word
if column tbad 23 10 rheology two > "$tmp/bad.out" 2>&1; then fail "NP 'two' was taken"; fi
grep -q "NP must be a whole number" "$tmp/bad.out" || fail "NP two: $(cat "$tmp/bad.out")"
# a NAME the run folder is made of: ../x made it outside $CHUTECORR_RUNS/columns
for bad in ../tbad a/b .x ''; do
  if column "$bad" 23 10 rheology > "$tmp/bad.out" 2>&1; then fail "NAME '$bad' was taken"; fi
  grep -q "NAME must be a plain name" "$tmp/bad.out" || fail "NAME '$bad': $(cat "$tmp/bad.out")"
done
[ -e "$tmp/tbad" ] && fail "NAME ../tbad made a run folder beside columns/"
if column tbad 23 30 rheology > "$tmp/bad.out" 2>&1; then fail "H 30 was taken"; fi
grep -q "H must be 10, 20 or 40" "$tmp/bad.out" || fail "H 30: $(cat "$tmp/bad.out")"
[ -e "$tmp/columns/tbad" ] && fail "a refused column left a run folder"
SIDE=40 LAGS="100 200" column tside 23 10 rheology > "$tmp/run.out" 2>&1 ||
  fail "the column failed: $(tail -n 5 "$tmp/run.out")"
col=$tmp/columns/tside
count() { awk -v t="$2" '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == t { n++ } END { print n + 0 }' "$1"; }
tile=$(awk '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == 2 && $5 < 20 && $6 < 10 { n++ } END { print n }' "$build/data.chute")
[ "$(count "$col/start.data" 2)" = $(( 8 * tile )) ] || fail "base grains $(count "$col/start.data" 2), not 8 x $tile"
[ $(( $(count "$col/start.data" 1) + $(count "$col/start.data" 2) )) = 18756 ] ||
  fail "grains in all $(( $(count "$col/start.data" 1) + $(count "$col/start.data" 2) )), not 4 x 4689"
grep -q "h 10: $(( 18756 - 8 * tile )) flowing + $(( 8 * tile )) base grains" "$col/progress.log" ||
  fail "progress: $(head -n 1 "$col/progress.log")"
/usr/bin/python3 - "$col/rep0.h5" << 'EOF' || fail "the replica's run file"
import sys
import h5py
a = h5py.File(sys.argv[1], "r").attrs
assert list(a["box"][:4]) == [0, 40, 0, 40], a["box"]
assert a["area"] == 1600, a["area"]
assert a["layer_zcenter"] == 6.0, a["layer_zcenter"]
assert list(a["lags_steps"]) == [100, 200], a["lags_steps"]
EOF
grep -q "column tside finished" "$col/progress.log" || fail "not finished"
echo "PASS: a 40 d x 40 d, h 10 column: 18756 grains on $(( 8 * tile )) base grains, layer at z 6, the lags asked for"
