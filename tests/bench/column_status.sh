#!/usr/bin/env bash
# bench/validation/column_status.py on the committed archive of 22 deg h 40 (finished at 1.2e7,
# stationary): the verdict line is its verdict.json's (drifts in per cent, rounded by hand here),
# the 2.5e5-step means since 1.1e7 are the four of its last chunk as stationarity.py --means gives
# them for the logs in column.sh's order (chunk 10 resumed once), the forecast is there, and a
# replica without its run file is said; a folder without verdict.json is refused.
#   column_status.sh REPO
set -euo pipefail
repo=$1
tool=$repo/bench/validation/column_status.py
arch=$repo/bench/validation/logs/columns/a22h40
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$(/usr/bin/python3 "$tool" "$arch" 1.1e7 rep11)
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
grep -q "^rep11: no run file" <<< "$out" || fail "the missing replica not said: $out"
if /usr/bin/python3 "$tool" "$repo/bench" 1e6 2> /dev/null; then fail "a folder without verdict.json taken"; fi
echo "column_status.py: verdict, means, forecast of a22h40's archive"
