#!/usr/bin/env bash
# (c) The r spacing behind the paper's "first four points": lambda_yy(eps = 0.1) of every row's
# production run file for fit spacings 0.25, 0.5, 0.75 and 1.0 d (4 points from r = 0), against
# the paper's Table I; the RMS relative deviation over the rows says which spacing the paper used.
#   bench/validation/spacing_scan.sh ROW...     (run files in $CHUTECORR_RUNS/production/ROW/prod.h5)
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
here=$(cd "$val/../.." && pwd)
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/production
printf 'spacing'; for r in "$@"; do printf '\t%s' "$r"; done; printf '\trms_rel_dev\n'
printf 'paper'; for r in "$@"; do printf '\t%s' "$(jq -r --arg r "$r" '.rows[$r].lambda_yy' "$val/paper.json")"; done; printf '\t-\n'
for sp in 0.25 0.5 0.75 1.0; do
  line=$sp sum=0
  for r in "$@"; do
    l=$("$here/build/fitcorr" fit --format json --bootstrap 0 --spacing "$sp" "$runs/$r/prod.h5" 2>/dev/null | jq .lambda_yy.value)
    p=$(jq -r --arg r "$r" '.rows[$r].lambda_yy' "$val/paper.json")
    line+=$(printf '\t%.3f' "$l")
    sum=$(awk -v s="$sum" -v l="$l" -v p="$p" 'BEGIN { print s + ((l - p) / p)^2 }')
  done
  printf '%s\t%.3f\n' "$line" "$(awk -v s="$sum" -v n=$# 'BEGIN { print sqrt(s / n) }')"
done
