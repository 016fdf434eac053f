#!/usr/bin/env bash
# The bench studies' run folders are safe to use while a job runs in them (bench/lib.sh):
# 1. a study started while it still runs (its lock held) stops, before it copies anything; a lock
#    let go within a moment is waited for;
# 2. private copies replace a file by a rename: a reader of the old one (LAMMPS reads its input
#    line by line) goes on reading it whole, and the new one is the tree's;
# 3. bench/hstop_driver.sh, whose angles share one folder, keeps its private copies per angle
#    (and an unknown COPIES policy is refused).
#   study_lock.sh REPO BUILD
set -euo pipefail
repo=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp CHUTECORR_BUILD=$build
fail() { echo "FAIL: $*"; exit 1; }

# 1. the lock held as a running study holds it
folder=$tmp/bench/time_mean
mkdir -p "$folder"
exec 8> "$folder/study.lock"
flock -n 8
if bash "$repo/bench/time_mean.sh" run 10 > "$tmp/out" 2>&1; then fail "a second start ran: $(cat "$tmp/out")"; fi
grep -q "time_mean.sh is already running in $folder" "$tmp/out" || fail "message: $(cat "$tmp/out")"
[ ! -e "$folder/chute.in" ] || fail "the second start copied chute.in"
exec 8>&-
# ... but a lock let go within a moment (a finished run's singleton orted still holding it) is
# waited for, not refused
folder=$tmp/bench/lock_wait
mkdir -p "$folder"
(flock 8; sleep 1) 8> "$folder/study.lock" &
sleep 0.2
(source "$repo/bench/lib.sh"; run_folder bench/lock_wait) > "$tmp/out" 2>&1 ||
  fail "a lock let go after 1 s was refused: $(cat "$tmp/out")"
wait

# 2. a reader of the old file keeps it
(
  source "$repo/bench/lib.sh"
  cd "$tmp"
  head -c 20000 /dev/zero | tr '\0' 'x' > chute.in  # longer than a stdio buffer
  exec 3< chute.in
  head -c 100 <&3 > /dev/null  # a reader part way through
  private_copies
  [ "$(cat <&3 | wc -c)" = 19900 ] || fail "the reader of the old chute.in lost its rest"
  cmp -s chute.in "$repo/inputs/chute.in" || fail "chute.in is not the tree's"
  cmp -s chuteplugin.so "$build/chuteplugin.so" || fail "chuteplugin.so is not the build's"
  [ -z "$(find . -maxdepth 1 -name '*.??????')" ] || fail "temporary files left: $(ls)"
)

# an unknown COPIES is refused, naming it (a typo was "ask" or "tree" by chance)
if (source "$repo/bench/lib.sh"; cd "$tmp"; COPIES=kep private_copies) > "$tmp/out" 2>&1; then
  fail "COPIES=kep accepted"
fi
grep -q "COPIES must be tree, keep or ask, got 'kep'" "$tmp/out" || fail "COPIES: $(cat "$tmp/out")"

# 3. two angles' private copies apart (a short pile at each; nothing at the folder's top level)
export BASES=generated
for theta in 25 26; do
  bash "$repo/bench/hstop_driver.sh" "$theta" 4 0.01 0.01 > "$tmp/out" 2>&1 || fail "driver $theta: $(cat "$tmp/out")"
  [ -f "$tmp/bench/hstop_driver/t$theta.private/chute.in" ] || fail "no private chute.in for $theta"
done
for f in chute.in chuteplugin.so halt.inc data.chute; do
  [ ! -e "$tmp/bench/hstop_driver/$f" ] || fail "$f shared by the angles' drivers"
done
echo "study locks and private copies: ok"
