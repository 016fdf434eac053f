#!/usr/bin/env bash
# bench/validation/archive_column.sh keeps a column's logs but not the one of the chunk or replica
# running now: in a tree of its own, a made-up column "x" with two finished chunks (chunk 0 killed
# once and resumed), replica 2 ended and chunk 2 running. The logs LAMMPS ended and the killed one
# a resume log follows are archived (paths scrubbed); chunk 2's is left out, with a message; the
# state is filed at 2e6 steps. Then the column finished: a replica table that fitcorr fails to
# make leaves the archive's previous one as it was; one it makes is filed.
#   archive_column.sh REPO
set -euo pipefail
repo=$1
source "$(dirname "$0")/tree.sh"  # tmp, fail, bench_tree
bench_tree validation/archive_column.sh
export CHUTECORR_RUNS=$tmp/runs
runs=$CHUTECORR_RUNS/columns/x
mkdir -p "$runs"
ended() { printf 'LAMMPS (29 Sep 2021)\nread from %s/columns/x\nTotal wall time: 0:01:00\n' "$CHUTECORR_RUNS" > "$runs/$1"; }
cut() { printf 'LAMMPS (29 Sep 2021)\nStep Atoms\n 1200000 9089\n' > "$runs/$1"; }
ended log.rep0; cut log.chunk0; ended log.chunk0.resume0
ended log.rep1; cut log.chunk1; cut log.chunk1.resume0; ended log.chunk1.resume1
ended log.rep2; cut log.chunk2
echo gz > "$runs/state.data.gz"
touch "$runs/chunk0.done" "$runs/chunk1.done"
echo "column x theta 25 h 20" > "$runs/progress.log"
# a NAME of ../x filed its state as inputs/x.data.gz and its logs beside logs/columns/
mkdir -p "$CHUTECORR_RUNS/x" && echo gz > "$CHUTECORR_RUNS/x/state.data.gz"
if bash "$tree/bench/validation/archive_column.sh" ../x > "$tmp/out" 2>&1; then fail "NAME ../x taken"; fi
grep -q "NAME must be a plain name" "$tmp/out" || fail "NAME ../x: $(cat "$tmp/out")"
[ -e "$tree/inputs/x.data.gz" ] && fail "NAME ../x filed a state outside inputs/states"
bash "$tree/bench/validation/archive_column.sh" x > "$tmp/out" 2>&1 || fail "archive: $(cat "$tmp/out")"
out=$tree/bench/validation/logs/columns/x
for f in log.rep0 log.chunk0 log.chunk0.resume0 log.rep1 log.chunk1 log.chunk1.resume0 log.chunk1.resume1 \
  log.rep2 progress.log; do
  [ -f "$out/$f" ] || fail "$f not archived"
done
[ -e "$out/log.chunk2" ] && fail "the running chunk's log was archived"
grep -q "log.chunk2 left out" "$tmp/out" || fail "no word of the log left out: $(cat "$tmp/out")"
[ "$(grep -c "left out" "$tmp/out")" = 1 ] || fail "more than one log left out: $(cat "$tmp/out")"
grep -q "$tmp" "$out/log.rep0" && fail "a machine path was archived"
[ "$(cat "$tree/inputs/states/x.steps")" = 2000000 ] || fail "steps $(cat "$tree/inputs/states/x.steps")"

# a finished column whose replica table fitcorr cannot make (a damaged replica: a made-up fitcorr
# that prints half a table and fails): the archive's previous replicas.md and .json stay as they
# were, no .part is left, and the run says so by its exit status; then one it can make is filed
echo "column x finished" >> "$runs/progress.log"
touch "$runs/chunk2.done" "$runs/rep0.h5" "$runs/rep1.h5" "$runs/rep2.h5"
ended log.chunk2
printf '#!/bin/sh\necho "| half a table"\nexit 2\n' > "$tree/build/fitcorr"
chmod +x "$tree/build/fitcorr"
echo previous > "$out/replicas.md"; echo '{"previous": true}' > "$out/replicas.json"
if bash "$tree/bench/validation/archive_column.sh" x > "$tmp/out" 2>&1; then fail "a failed fitcorr ended with exit 0"; fi
[ "$(cat "$out/replicas.md")" = previous ] || fail "replicas.md replaced by a failed table: $(cat "$out/replicas.md")"
[ "$(cat "$out/replicas.json")" = '{"previous": true}' ] || fail "replicas.json replaced"
ls "$out" "$tree/inputs/states" | grep -q '\.part$' && fail ".part left: $(ls "$out" "$tree/inputs/states")"
printf '#!/bin/sh\necho "| the table $*"\n' > "$tree/build/fitcorr"
bash "$tree/bench/validation/archive_column.sh" x > "$tmp/out" 2>&1 || fail "archive: $(cat "$tmp/out")"
grep -q "the table table rep0.h5 rep1.h5 rep2.h5 --replicas --format json" "$out/replicas.json" ||
  fail "replicas.json: $(cat "$out/replicas.json")"
grep -q "the table table rep0.h5 rep1.h5 rep2.h5 --replicas$" "$out/replicas.md" || fail "replicas.md: $(cat "$out/replicas.md")"
[ "$(cat "$tree/inputs/states/x.steps")" = 3000000 ] || fail "steps $(cat "$tree/inputs/states/x.steps")"
echo "archive_column.sh: the ended and the resumed logs kept, the running chunk's left out; a failed table replaces nothing"
