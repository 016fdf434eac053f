#!/usr/bin/env bash
# Production length against the error bar: lambda_yy(eps = 0.1) and its block-bootstrap error from
# the first N blocks of a run file (what a run of N blocks would have given), N = 2, 4, ... all.
#   bench/production_length.sh RUN.h5 [TAU_PER_BLOCK] [NAME]
# Writes bench/results/production_length_NAME.tsv and docs/figures/production_length_NAME.svg.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
file=$1 tau=${2:-1} name=${3:-run}
mkdir -p "$res" "$here/docs/figures"
total=$("$build/fitcorr" fit --format json --bootstrap 0 "$file" | jq .blocks)
tsv=$res/production_length_$name.tsv
printf 'blocks\ttau\tlambda_yy\tlambda_yy_err\trel_err\tvx\tvx_err\n' > "$tsv"
n=2
while :; do
  [ "$n" -gt "$total" ] && n=$total
  "$build/fitcorr" fit --format json --bootstrap 200 --first-blocks "$n" "$file" |
    jq -r --argjson tau "$tau" '[.blocks, .blocks * $tau, .lambda_yy.value, .lambda_yy.err,
      .lambda_yy.err / .lambda_yy.value, .vx.value, .vx.err] | @tsv' >> "$tsv"
  [ "$n" -eq "$total" ] && break
  n=$(( n * 2 ))
done
"$build/bench/plot_table" "$tsv" "$here/docs/figures/production_length_$name.svg" --x tau \
  --y rel_err --logx --logy --title "lambda_yy(eps 0.1): relative error bar against production length ($name)" \
  --xlabel "simulated time / tau0" --ylabel "relative error of lambda_yy"
cat "$tsv"
