#!/usr/bin/env bash
# bench/validation/replicate_state.sh in a tree of its own (it writes inputs/states/DST): a DST
# that exists is refused and left as it was (it was replaced without a word), as are a DST that
# is no state's name and a RELAX that is no step count, before LAMMPS runs; a tiling that LAMMPS
# refuses (N 1.5) leaves no DST and no .part file; a real one (t23h10 2 x 2, 10 steps) has four
# times SRC's grains and SRC's steps + 10.
#   replicate_state.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
source "$(dirname "$0")/tree.sh"  # tmp, fail, bench_tree
bench_tree validation/replicate_state.sh
cp "$repo/inputs/chute.in" "$tree/inputs/"
cp "$repo/inputs/states/t23h10.data.gz" "$repo/inputs/states/t23h10.steps" "$tree/inputs/states/"
echo "an earlier state" > "$tree/inputs/states/old.data.gz"
echo 7 > "$tree/inputs/states/old.steps"
tool=(env CHUTECORR_BUILD="$build" CHUTECORR_RUNS="$tmp/runs" bash "$tree/bench/validation/replicate_state.sh")
grains() { zcat "$1" | awk '/ atoms$/ && !n { n = $1 } END { print n }'; }

refused() {  # refused MESSAGE ARGS...: exit 2 with MESSAGE, before any run folder
  local message=$1; shift
  if "${tool[@]}" "$@" 2> "$tmp/err"; then fail "accepted: $*"; fi
  grep -q "$message" "$tmp/err" || fail "no '$message' for $*: $(cat "$tmp/err")"
  [ ! -e "$tmp/runs" ] || fail "a run folder made for $*"
}
refused "exists: DST must be a new state" t23h10 old 23 2 10
[ "$(cat "$tree/inputs/states/old.data.gz")" = "an earlier state" ] || fail "the existing DST was replaced"
[ "$(cat "$tree/inputs/states/old.steps")" = 7 ] || fail "the existing DST's steps were replaced"
refused "exists: DST must be a new state" t23h10 t23h10 23 2 10
refused "DST must be a plain name" t23h10 ../w 23 2 10
refused "SRC must be a plain name" ../states/t23h10 w 23 2 10
refused "RELAX must be a whole number" t23h10 w 23 2 1e5x
refused "SRC nothere has no" nothere w 23 2 10
refused "does not end in its h" old w 23 2 10
refused "usage" t23h10

# LAMMPS refuses the tiling: no DST, no .part
if "${tool[@]}" t23h10 w 23 1.5 10 > "$tmp/out" 2>&1; then fail "replicate 1.5 ran"; fi
ls "$tree/inputs/states" | grep -q '^w\.' && fail "a DST or .part left by a failed run: $(ls "$tree/inputs/states")"

# a real tiling
"${tool[@]}" t23h10 w 23 2 10 > "$tmp/out" 2>&1 || fail "the tiling failed: $(tail -5 "$tmp/out")"
src=$(grains "$tree/inputs/states/t23h10.data.gz") dst=$(grains "$tree/inputs/states/w.data.gz")
[ "$dst" = $(( 4 * src )) ] || fail "DST has $dst grains, not 4 x $src"
[ "$(cat "$tree/inputs/states/w.steps")" = $(( $(cat "$tree/inputs/states/t23h10.steps") + 10 )) ] ||
  fail "DST's steps $(cat "$tree/inputs/states/w.steps")"
ls "$tree/inputs/states" | grep -q '\.part$' && fail ".part left: $(ls "$tree/inputs/states")"
echo "replicate_state.sh: a new DST only, whole or not at all"
