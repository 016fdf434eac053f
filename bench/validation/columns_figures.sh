#!/usr/bin/env bash
# The paper's own plots of Table I's columns (issue #11, item 5): lambda_yy(eps = 0.1) against I
# and against h_stop, for Table I (paper.json) and for every finished pre-registered column that
# is stationary (logs/columns/NAME/replicas.json: the replica mean and its standard error
# s/sqrt(3)), with I under the registered convention (I_bulk). docs/figures/columns_lambda_yy_vs_{I,hstop}.svg and
# bench/results/columns_lambda_yy.tsv.
#   bench/validation/columns_figures.sh [OUT]
# OUT, a folder: the three files go there instead (ctest redraws them so and compares them with
# the committed ones).
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
val=$here/bench/validation
tsv=$res/columns_lambda_yy.tsv figures=$here/docs/figures
if [ $# -gt 0 ]; then
  [ -d "$1" ] || { echo "columns_figures.sh: OUT $1 is not a folder" >&2; exit 2; }
  tsv=$1/columns_lambda_yy.tsv figures=$1
fi
mapfile -t columns < <(table_columns)
{
  printf 'source\ttheta\th\tI\th_stop\tlambda_yy\tlambda_yy_err\n'
  jq -r '.rows[] | select(.I != null) | ["Table_I", .theta, .h, .I, .h_stop, .lambda_yy, 0] | @tsv' \
    "$val/paper.json"
  # the Table I columns that are results (bench/lib.sh): issue #12's protocol row p23h40,
  # drawn as one, was a second 23 deg h 40 point
  for f in "${columns[@]}"; do
    jq -r --slurpfile p "$val/paper.json" '.quantities as $q |
      ($p[0].rows[] | select(.theta == $q.theta.mean and .h == $q.h.mean) | .h_stop) as $hs |
      ["columns_h\($q.h.mean)", $q.theta.mean, $q.h.mean, $q.I_bulk.mean, $hs,
       $q.lambda_yy.mean, $q.lambda_yy.se_replicas] | @tsv' "$f"
  done
} > "$tsv"
for x in I h_stop; do
  "$build/bench/plot_table" "$tsv" "$figures/columns_lambda_yy_vs_$x.svg" --x "$x" \
    --y lambda_yy --err lambda_yy_err --group source \
    --title "lambda_yy (strain 0.1) against $x: Table I and the pre-registered columns" \
    --xlabel "$x" --ylabel "lambda_yy / d"
done
cat "$tsv"
