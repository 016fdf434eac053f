#!/usr/bin/env bash
# bench/validation/column_from_git.sh on a machine without the run folder. In a tree of its own,
# a column "x" (25 degrees, h 20) kept as the repository keeps an unfinished one: its state after
# two chunks (the committed a25h20 state, filed at step 2e6), the logs of those chunks and of a
# third archived mid-chunk. Made anew: chunks 0 and 1 marked done with their logs, not the third's;
# chunk1.restart holds the state at step 2e6 as LAMMPS reads it; column.sh goes on from it (its
# replica 2 starts at 2e6). An existing run folder and a finished column are refused. A replica
# measured again from a state at its step (replica_again.sh) starts there, and is never measured over.
#   column_from_git.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d) pid=
trap 'if [ -n "$pid" ]; then kill -- -"$pid" 2>/dev/null || true; fi; rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp/runs CHUTECORR_BUILD=$build
fail() { echo "FAIL: $*"; exit 1; }
source "$(dirname "$0")/kill_when_written.sh"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tree=$tmp/tree
mkdir -p "$tree/inputs/states" "$tree/bench/validation"
cp "$repo/inputs/chute.in" "$tree/inputs/"
cp "$repo/bench/resume.sh" "$tree/bench/"
cp "$repo"/bench/validation/{column.sh,column_from_git.sh,rebase_state.py,stationarity.py} \
  "$tree/bench/validation/"
keep() {  # keep NAME CHUNKS_DONE [finished]: a column as archive_column.sh leaves it
  local out=$tree/bench/validation/logs/columns/$1 from=$repo/bench/validation/logs/columns/a25h20
  mkdir -p "$out"
  cp "$repo/inputs/states/a25h20.data.gz" "$tree/inputs/states/$1.data.gz"
  echo $(( $2 * 1000000 )) > "$tree/inputs/states/$1.steps"
  cp "$from"/log.rep[0-2] "$from"/log.chunk[0-2] "$out/"
  grep -v finished "$from/progress.log" > "$out/progress.log"
  [ -z "${3:-}" ] || echo "2026-01-01T00:00:00Z column $1 finished" >> "$out/progress.log"
}
keep x 2
keep y 3 finished
make=(bash "$tree/bench/validation/column_from_git.sh")
col=$CHUTECORR_RUNS/columns/x
"${make[@]}" x 25 20 > "$tmp/make.out" 2>&1 || fail "not made: $(cat "$tmp/make.out")"
for k in 0 1; do [ -f "$col/chunk$k.done" ] && [ -f "$col/log.chunk$k" ] || fail "chunk $k"; done
[ -e "$col/chunk2.done" ] || [ -e "$col/log.chunk2" ] || [ -e "$col/log.rep2" ] &&
  fail "chunk 2, archived mid-chunk, was taken as done or its logs copied"
printf 'read_restart %s\nprint "RESTART $(step) $(atoms)"\n' "$col/chunk1.restart" > "$tmp/step.in"
read -r step atoms < <("$build/lmp" -in "$tmp/step.in" -log none | awk '/^RESTART/ { print $2, $3 }')
[ "$step" = 2000000 ] && [ "$atoms" = 9089 ] || fail "chunk1.restart: step $step, $atoms grains"
# the column's own folder is never replaced; a finished column has nothing to go on with
"${make[@]}" x 25 20 > "$tmp/again.out" 2>&1 && fail "an existing run folder was replaced"
grep -q "exists already" "$tmp/again.out" || fail "again: $(cat "$tmp/again.out")"
"${make[@]}" y 25 20 > "$tmp/done.out" 2>&1 && fail "a finished column was made anew"
grep -q "is finished" "$tmp/done.out" || fail "finished: $(cat "$tmp/done.out")"
# column.sh goes on: its replica 2 starts from the remade file, at step 2e6
# (its PARENT is not read once chunk 0 is done: one that does not exist here is no error)
column=(env MEASURE=100 bash "$tree/bench/validation/column.sh" x 25 20 "$tmp/no-such-parent.data")
kill_when_written "$col/rep2.restart" 300 "$tmp/column.out" "${column[@]}"
first=$(awk '/^ *Step/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { print $1; exit }' "$col/log.rep2")
last=$(awk '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 } on && $1 ~ /^[0-9]+$/ { s = $1 } END { print s }' \
  "$col/log.rep2")
[ "$first" = 2000000 ] && [ "$last" = 2000100 ] || fail "replica 2 ran from $first to $last"
[ ! -e "$col/start.data" ] &&
  ! awk '/made anew/ { on = 1 } on && /^continuing|rebase/' "$col/progress.log" | grep -q . ||
  fail "the parent was read after chunk 0: $(tail -n 3 "$col/progress.log")"
# a replica whose run file was lost, measured again from a state at its step (replica_again.sh)
again=(env MEASURE=100 bash "$repo/bench/validation/replica_again.sh" x rep1b 1000000
  "$tree/inputs/states/x.data.gz")
"${again[@]}" > "$tmp/rep1b.out" 2>&1 || fail "replica_again.sh: $(cat "$tmp/rep1b.out")"
first=$(awk '/^ *Step/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { print $1; exit }' "$col/log.rep1b")
last=$(awk '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 } on && $1 ~ /^[0-9]+$/ { s = $1 } END { print s }' \
  "$col/log.rep1b")
[ "$first" = 1000000 ] && [ "$last" = 1000100 ] || fail "rep1b ran from $first to $last"
[ -f "$col/rep1b.h5" ] || fail "rep1b.h5 not written"
"${again[@]}" > "$tmp/rep1b.again" 2>&1 && fail "rep1b was measured over"
grep -q "is never measured over" "$tmp/rep1b.again" || fail "again: $(cat "$tmp/rep1b.again")"
echo "PASS: x made anew at step 2000000 (2 chunks done); column.sh went on from it; a replica measured again at step 1000000"
