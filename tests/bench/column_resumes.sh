#!/usr/bin/env bash
# bench/validation/column.sh killed inside a chunk goes on from the chunk's newest whole restart
# file, passing over one that the kill cut short (LAMMPS writes a restart file in place, its magic
# string last). The 25-degree h 20 column continued from its committed state in one chunk of
# 20 000 steps (1000 measured, restart files every 2000): killed once both restart files exist,
# the newer one cut to half its size, then run again to the chunk's end (after a rerun whose own
# copies differ from the tree's was refused).
#   column_resumes.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d) pid=
trap 'if [ -n "$pid" ]; then kill -- -"$pid" 2>/dev/null || true; fi; rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp CHUTECORR_BUILD=$build CHUNK=20000 MEASURE=1000 RESTART_EVERY=2000 \
  MAXCHUNKS=1
col=$tmp/columns/tcut
fail() { echo "FAIL: $*"; exit 1; }
source "$(dirname "$0")/kill_when_written.sh"
column=(bash "$repo/bench/validation/column.sh" tcut 25 20 "$repo/inputs/states/a25h20.data.gz")
# the same column started again while it runs (a chain launched twice) stops at once
second_start() {
  if RUN_LOCK_WAIT=0 "${column[@]}" > "$tmp/twice.out" 2>&1; then
    fail "a second run of the column was let in"
  fi
  grep -q "column tcut is already running" "$tmp/twice.out" || fail "twice: $(cat "$tmp/twice.out")"
}
before_kill=second_start
kill_when_written "$col/chunk0.restart.b" 120 "$tmp/first.out" "${column[@]}"
before_kill=
[ -f "$col/chunk0.done" ] && fail "the chunk finished before the kill"
newer=$col/chunk0.restart.b older=$col/chunk0.restart.a
[ "$older" -nt "$newer" ] && { newer=$col/chunk0.restart.a older=$col/chunk0.restart.b; }
# the older file's step, as LAMMPS reads it
printf 'read_restart %s\nvariable s equal step\nprint "RESTART_STEP ${s}"\n' "$older" > "$tmp/step.in"
older_step=$("$build/lmp" -in "$tmp/step.in" -log none | awk '/^RESTART_STEP/ { print $2 }')
[ -n "$older_step" ] || fail "LAMMPS could not read the older restart file"
truncate -s "$(( $(stat -c %s "$newer") / 2 ))" "$newer"
touch "$newer"  # still the newest
# the column's own input no longer the tree's (as after the tree changed): a rerun stops, naming
# it, and goes on with its own only when told
echo "# the column's own copy" >> "$col/chute.in"
if "${column[@]}" > "$tmp/changed.out" 2>&1; then fail "a column whose copies differ went on"; fi
grep -q "the run's own chute.in in $col differ from the tree's" "$tmp/changed.out" ||
  fail "changed copies: $(cat "$tmp/changed.out")"
COPIES=keep "${column[@]}" > "$tmp/second.out" 2>&1 ||
  fail "the resumed column failed: $(tail -n 5 "$tmp/second.out")"
tail -n 1 "$col/chute.in" | grep -q "the column's own copy" || fail "keep did not keep its chute.in"
grep -q "chunk 0 resumed from its restart file" "$col/progress.log" || fail "not resumed"
first_step=$(awk '/^ *Step/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { print $1; exit }' \
  "$col/log.chunk0.resume0")
[ "$first_step" = "$older_step" ] ||
  fail "the resumed run starts at step $first_step, not at the whole file's $older_step"
last_step=$(awk '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 } on && $1 ~ /^[0-9]+$/ { s = $1 } END { print s }' \
  "$col/log.chunk0.resume0")
[ "$last_step" = 20000 ] || fail "the resumed run ends at step $last_step, not 20000"
[ -f "$col/chunk0.done" ] && [ -s "$col/state.data.gz" ] && gzip -t "$col/state.data.gz" ||
  fail "no finished chunk and end state"
ls "$col"/chunk0.restart.* "$col"/resume0.restart 2>/dev/null && fail "restart files left behind"
echo "PASS: killed, the newer restart file cut short; resumed from the whole one (step $older_step) to 20000"
