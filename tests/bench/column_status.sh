#!/usr/bin/env bash
# bench/validation/column_status.py on the committed archive of 22 deg h 40 (finished at 1.2e7,
# stationary): the verdict line is its verdict.json's (drifts in per cent, rounded by hand here),
# the 2.5e5-step means since 1.1e7 are the four of its last chunk as stationarity.py --means gives
# them for the logs in column.sh's order (chunk 10 resumed once), the forecast is there, and a
# replica without its run file is said after the rest, with exit 1; a folder without
# verdict.json, a SINCE that is no step (nan and inf were a traceback, -5 was taken) or at the
# column's end (an empty list, exit 0) and a cut verdict.json are refused.
#   column_status.sh REPO
set -euo pipefail
repo=$1
tool=$repo/bench/validation/column_status.py
arch=$repo/bench/validation/logs/columns/a22h40
fail() { echo "FAIL: $*" >&2; exit 1; }
status=0
out=$(/usr/bin/python3 "$tool" "$arch" 1.1e7 rep11 2>&1) || status=$?
[ "$status" = 1 ] || fail "a missing replica: exit $status, not 1"
vx=$(jq -r '.vx.drift * 100 | . * 100 | round / 100' "$arch/verdict.json")
grep -q "^verdict at 1.2e+07: stationary over the last 3e+06 steps: vx $vx ± " <<< "$out" ||
  grep -q "^verdict at 1.2e+07: stationary over the last 3e+06 steps: vx ${vx}0 ± " <<< "$out" ||
  fail "verdict line (vx drift $vx %): $out"
logs=$(cd "$arch" && for j in $(seq 0 11); do ls log.rep$j log.chunk$j log.chunk$j.resume* 2>/dev/null || true; done)
expect=$(cd "$arch" && /usr/bin/python3 "$repo/bench/validation/stationarity.py" --means 2.5e5 --since 1.1e7 $logs |
  jq -r '[.[] | .vx * 100 | round / 100 | tostring] | join(", ")')
means=$(sed -n 's/^<v_x> in 2.5e5-step means since 1.1e7: \([^|]*\) |.*/\1/p' <<< "$out")
[ "$(tr -d ' ' <<< "$means")" = "$(tr -d ' ' <<< "$expect")" ] || fail "means '$means', not '$expect'"
[ "$(tr ',' '\n' <<< "$means" | wc -l)" = 4 ] || fail "not four means: $means"
grep -q "^forecast from 1.2e+07 (not a verdict): level " <<< "$out" || fail "no forecast: $out"
grep -q "^column_status.py: rep11: no run file" <<< "$out" || fail "the missing replica not said: $out"
if /usr/bin/python3 "$tool" "$repo/bench" 1e6 2> /dev/null; then fail "a folder without verdict.json taken"; fi
for since in nan inf -5 abc; do
  said=$(/usr/bin/python3 "$tool" "$arch" "$since" 2>&1) && fail "SINCE $since taken"
  grep -q "^column_status.py: SINCE must be a step" <<< "$said" || fail "SINCE $since: $said"
done
said=$(/usr/bin/python3 "$tool" "$arch" 1.2e7 2>&1) && fail "SINCE at the column's end taken: $said"
grep -q "^column_status.py: no 2.5e5-step mean of the logs ends after SINCE 1.2e7" <<< "$said" ||
  fail "SINCE at the end: $said"
cut=$(mktemp -d)
trap 'rm -rf "$cut"' EXIT
cp "$arch"/log.* "$cut/" && head -c 50 "$arch/verdict.json" > "$cut/verdict.json"
said=$(/usr/bin/python3 "$tool" "$cut" 1.1e7 2>&1) && fail "a cut verdict.json taken: $said"
grep -q "verdict.json is not a verdict of stationarity.py" <<< "$said" || fail "cut verdict: $said"
echo "column_status.py: verdict, means, forecast of a22h40's archive"
