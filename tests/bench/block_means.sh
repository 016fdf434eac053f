#!/usr/bin/env bash
# stationarity.py --means: the pile's means over blocks of 2.5e5 steps, on made-up logs whose
# <v_x> at step s is s/1e4 (so a full block ending at E has the mean E/1e4 - 12, of 25 rows), read
# as column.sh passes them: a chunk cut at 6e5 and its resume log repeating 5e5-6e5 (each step
# counted once), and a gap (7.1e5-7.5e5 never logged) that the block's row count shows; options
# the chosen output does not use (--since without --means, ...) are refused by name.
#   block_means.sh REPO
set -euo pipefail
repo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
log() {  # log FILE FIRST LAST [SKIP_FROM SKIP_TO]
  { echo "Step Atoms f_scene[1] f_scene[2] f_scene[3] f_scene[4] f_scene[5] f_scene[6]"
    for ((s = $2; s <= $3; s += 10000)); do
      ((s >= ${4:-1} && s <= ${5:-0})) && continue
      echo "$s 17889 41.0 17433 $((s / 10000)) 0 $((2 * s / 10000)) 0"
    done
    echo "Loop time of 1 on 1 procs"; } > "$1"
}
log "$tmp/log.chunk0" 0 600000
log "$tmp/log.chunk0.resume0" 500000 1000000 710000 750000
/usr/bin/python3 "$repo/bench/validation/stationarity.py" --means 2.5e5 --since 2.5e5 \
  "$tmp/log.chunk0" "$tmp/log.chunk0.resume0" > "$tmp/means.json"
# an option the chosen output does not use is a usage error naming it, not ignored
refuse() {  # refuse WORD ARGS...: exit 2 and a message naming WORD
  local word=$1; shift
  if /usr/bin/python3 "$repo/bench/validation/stationarity.py" "$@" "$tmp/log.chunk0" 2> "$tmp/err" > /dev/null; then
    echo "stationarity.py $* was not refused" >&2; exit 1; fi
  grep -q -- "$word" "$tmp/err" || { echo "stationarity.py $*: no $word in: $(cat "$tmp/err")" >&2; exit 1; }
}
refuse --since --since 2.5e5
refuse --means --means 2.5e5 --span 3e6
refuse --means --means 2.5e5 --json "$tmp/v.json"
refuse --means --means 2.5e5 --first-stationary
refuse --json --first-stationary --json "$tmp/v.json"
refuse --span --span nan
: > "$tmp/empty.log"
if /usr/bin/python3 "$repo/bench/validation/stationarity.py" --first-stationary "$tmp/empty.log" 2> "$tmp/err"; then
  echo "--first-stationary of an empty log was not refused" >&2; exit 1; fi
grep -q "too few thermo rows" "$tmp/err" || { echo "empty log: $(cat "$tmp/err")" >&2; exit 1; }
refuse --span --span -1
refuse --span --span inf
/usr/bin/python3 - "$tmp/means.json" << 'PY'
import json, sys
got = json.load(open(sys.argv[1]))
ends = [b["end"] for b in got]
assert ends == [500000, 750000, 1000000], ends
for b in got:
    steps = [s for s in range(b["end"] - 240000, b["end"] + 1, 10000) if not 710000 <= s <= 750000]
    vx = sum(s / 1e4 for s in steps) / len(steps)
    assert b["rows"] == len(steps), (b, len(steps))
    assert abs(b["vx"] - vx) < 1e-9 and abs(b["ke"] - 2 * vx) < 1e-9 and b["h"] == 41.0, (b, vx)
assert got[1]["rows"] == 20 and got[0]["rows"] == 25
print("block_means.sh: 2.5e5-step means of each step once, a part-logged block's rows counted")
PY
