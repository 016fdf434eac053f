#!/usr/bin/env bash
# bench/equilibrate.sh on a small pile (6 d x 6 d, 409 grains: h 10 at the fill's packing), in
# chunks of 100 steps: 200 steps are two chunks, the state and its step count filed in STATES;
# the same command again runs nothing; TOTAL_STEPS 300 runs one more chunk, from the restart file.
# A TOTAL_STEPS or CHUNK that is no whole number of steps (1e7: the loop's test was an error, and
# the loop never ended) is refused before the run folder is made.
#   equilibrate.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export CHUTECORR_RUNS=$tmp/runs CHUTECORR_BUILD=$build STATES=$tmp/states LX=6 LY=6 CHUNK=100
eq() { bash "$repo/bench/equilibrate.sh" x 25 409 0 "$@"; }
for bad in 1e7 0 -5 100x; do
  if timeout 60 bash "$repo/bench/equilibrate.sh" x 25 409 0 "$bad" > "$tmp/out" 2>&1; then fail "TOTAL_STEPS $bad taken"; fi
  grep -q "TOTAL_STEPS must be a whole number" "$tmp/out" || fail "TOTAL_STEPS $bad: $(cat "$tmp/out")"
done
if bash "$repo/bench/equilibrate.sh" ../x 25 409 0 200 > "$tmp/out" 2>&1; then fail "NAME ../x taken"; fi
grep -q "NAME must be a plain name" "$tmp/out" || fail "NAME ../x: $(cat "$tmp/out")"
if bash "$repo/bench/equilibrate.sh" x 25 > "$tmp/out" 2>&1; then fail "two arguments taken"; fi
grep -q "^usage: bench/equilibrate.sh NAME THETA N BAGNOLD" "$tmp/out" || fail "two arguments: $(cat "$tmp/out")"
if CHUNK=5e2 eq 200 > "$tmp/out" 2>&1; then fail "CHUNK 5e2 taken"; fi
grep -q "CHUNK must be a whole number" "$tmp/out" || fail "CHUNK 5e2: $(cat "$tmp/out")"
[ ! -e "$tmp/runs" ] || fail "a refused run made its run folder"
eq 200 > "$tmp/out" 2>&1 || fail "equilibrate: $(tail -5 "$tmp/out")"
[ "$(cat "$tmp/states/x.steps")" = 200 ] || fail "steps $(cat "$tmp/states/x.steps")"
[ -f "$tmp/runs/x/log.chunk0" ] && [ -f "$tmp/runs/x/log.chunk1" ] || fail "not two chunks: $(ls "$tmp/runs/x")"
grains=$(zcat "$tmp/states/x.data.gz" | awk '/ atoms$/ && !n { n = $1 } END { print n }')
[ "$grains" -ge 409 ] || fail "the state holds $grains grains"
eq 200 > "$tmp/out" 2>&1 || fail "again: $(tail -5 "$tmp/out")"
[ ! -f "$tmp/runs/x/log.chunk2" ] || fail "a finished equilibration ran again"
eq 300 > "$tmp/out" 2>&1 || fail "on: $(tail -5 "$tmp/out")"
[ "$(cat "$tmp/states/x.steps")" = 300 ] || fail "steps after going on $(cat "$tmp/states/x.steps")"
grep -q "Reading restart file" "$tmp/runs/x/log.chunk2" || fail "chunk 2 did not go on from the restart file"
ls "$tmp/states" | grep -q '\.part$' && fail ".part left: $(ls "$tmp/states")"
echo "equilibrate.sh: chunks filed, resumed from the restart file, bad step counts refused"
