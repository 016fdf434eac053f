#!/usr/bin/env bash
# bench/hstop_driver.sh stopped part way through a pile goes on from the pile's newest restart
# file, not from its beginning: a 4 d pile of 20 tau0 (restart files every 5 tau0) is killed once
# its second restart file exists (step 100000), then the driver is run again. With CUT, that
# newest file is first cut short, as a kill while LAMMPS writes it would leave it: the driver
# must then go on from the older whole file (step 50000).
#   hstop_driver_resumes.sh REPO BUILD [CUT]
set -euo pipefail
repo=$1 build=$2 cut=${3:-}
tmp=$(mktemp -d) pid=
trap 'if [ -n "$pid" ]; then kill -- -"$pid" 2>/dev/null || true; fi; rm -rf "$tmp"' EXIT
export CHUTECORR_RUNS=$tmp CHUTECORR_BUILD=$build BASES=authors RESTART_EVERY=50000
pile=$tmp/bench/hstop_driver/authors_h4
fail() { echo "FAIL: $*"; exit 1; }
source "$(dirname "$0")/kill_when_written.sh"
# the same angle's driver started again while it runs stops at once (RUN_LOCK_WAIT=0: a wait for
# the lock would let the run write its next restart file before the kill, bench/resume.sh)
second_start() {
  if RUN_LOCK_WAIT=0 bash "$repo/bench/hstop_driver.sh" 25 4 20 20 > "$tmp/twice.out" 2>&1; then
    fail "a second driver of the same piles was let in"
  fi
  grep -q "the 25-degree piles are already being run" "$tmp/twice.out" || fail "twice: $(cat "$tmp/twice.out")"
}
before_kill=second_start
kill_when_written "$pile.restart.b" 120 "$tmp/first.out" bash "$repo/bench/hstop_driver.sh" 25 4 20 20
before_kill=
grep -q "^authors	4	" "$tmp/bench/hstop_driver/t25.tsv" && fail "the killed pile has a row"
from=authors_h4.restart.b from_step=100000
if [ -n "$cut" ]; then
  truncate -s "$(( $(stat -c %s "$pile.restart.b") / 2 ))" "$pile.restart.b"
  touch "$pile.restart.b"  # still the newest
  from=authors_h4.restart.a from_step=50000
fi
bash "$repo/bench/hstop_driver.sh" 25 4 20 20 > "$tmp/second.out" 2> "$tmp/second.err" ||
  fail "the driver did not go on: $(tail -n 5 "$tmp/second.err")"
grep -qF "authors_h4: on from its restart file ($from)" "$tmp/second.err" ||
  fail "not resumed from $from: $(cat "$tmp/second.err")"
first_step=$(awk '/^ *Step/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { print $1; exit }' "$pile.resume0.log")
[ "$first_step" = "$from_step" ] || fail "the resumed run starts at step $first_step, not at $from's $from_step"
row=$(grep "^authors	4	" "$tmp/bench/hstop_driver/t25.tsv") || fail "no row for the pile"
[ "$(cut -f4 <<< "$row")" = 200000 ] && [ "$(cut -f5 <<< "$row")" = 20 ] || fail "row $row: not 200000 steps, 20 tau0"
series=$(awk '$1 == "authors_h4" { printf "%s ", $2 }' "$tmp/bench/hstop_driver/t25_series.tsv")
[ "$series" = "0 10 20 " ] || fail "series tau '$series', expected each of 0 10 20 once"
ls "$pile".restart* "$pile".resume.restart 2>/dev/null && fail "restart files left behind"
echo "PASS: the killed pile went on from step $from_step ($from) to 200000; one row, series 0 10 20"
