#!/usr/bin/env bash
# L_yy / lambda_yy against the strain (issue #16, item 5; docs/validation.md, "L against
# lambda"): Pouliquen's 0.07 level over the paper's fitted length, per lag, from the archived
# fits of bench/validation (ROW.fit.json; an exponential gives ln(1/0.07) = 2.66).
#   bench/validation/l_over_lambda.sh   bench/results/l_over_lambda.tsv, docs/figures/l_over_lambda.svg
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
val=$here/bench/validation
tsv=$res/l_over_lambda.tsv
printf 'row\tstrain\tL_over_lambda_yy\n' > "$tsv"
for row in t21h20 t23h40nb t25h20nb t26h20nb t25h20.surface; do
  jq -r --arg row "$row" '.lags[] | .strain as $s | .components[] | select(.name == "yy") |
    select(.L.value != null and .lambda.value != null) |
    [$row, $s, (.L.value / .lambda.value)] | @tsv' "$val/$row.fit.json" >> "$tsv"
done
"$build/bench/plot_table" "$tsv" "$here/docs/figures/l_over_lambda.svg" --x strain \
  --y L_over_lambda_yy --group row --logx \
  --title "L_yy / lambda_yy against strain (exponential: 2.66)" --xlabel "strain gdot dt" \
  --ylabel "L_yy / lambda_yy"
cat "$tsv"
