#!/usr/bin/env bash
# The paper's Appendix A across columns (issue #16, item 4): sigma_y^2(0) = <(u_y^inst)^2> /
# (gdot d)^2 against I, for Table I's ten columns (paper.json) and for ours (every bulk row of
# results.json that has I and <(u^inst)^2>, and the finished pre-registered columns'
# replicas.json), with the least-squares slope of ln sigma_y^2(0) against ln I per source, over
# all I and over I <= 0.1 (the paper's "sigma^2(0) ~ I^-1 in the limit I -> 0"), and the fit
# sigma_y^2(0) = a + b / I.
#   bench/appendix_a.sh [OUT]   bench/results/sigma2_vs_I.tsv, docs/figures/sigma2_vs_I.svg, slopes
# OUT, a folder: the two files go there instead (ctest redraws them so and compares them with the
# committed ones: a column finished since, or a row of results.json changed, fails it).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
val=$here/bench/validation
tsv=$res/sigma2_vs_I.tsv figure=$here/docs/figures/sigma2_vs_I.svg
if [ $# -gt 0 ]; then
  [ -d "$1" ] || { echo "appendix_a.sh: OUT $1 is not a folder" >&2; exit 2; }
  tsv=$1/sigma2_vs_I.tsv figure=$1/sigma2_vs_I.svg
fi
mapfile -t columns < <(table_columns)
{
  printf 'source\ttheta\th\tI\tsigma2y0\n'
  jq -r '.rows[] | select(.I != null) |
    ["Table_I", .theta, .h, .I, (.u2[1] / (.gammadot * .gammadot))] | @tsv' "$val/paper.json"
  jq -r '.[] | select(.I != null and .u2 != null) |
    ["ours_earlier_rows", .theta, .h, .I, (.u2[1] / (.gammadot * .gammadot))] | @tsv' \
    "$val/results.json"
  # the finished Table I columns that are results (table_columns, bench/lib.sh)
  for f in "${columns[@]}"; do
    jq -r '.quantities as $q | ["ours_registered", $q.theta.mean, $q.h.mean, $q.I_bulk.mean,
      ($q.u2iy.mean / ($q.gammadot.mean * $q.gammadot.mean))] | @tsv' "$f"
  done
} > "$tsv"
slope() {  # source max_I: least-squares slope of ln sigma2 against ln I
  awk -F'\t' -v s="$1" -v imax="$2" 'NR > 1 && $1 == s && $4 <= imax {
      x = log($4); y = log($5); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { if (n < 2) print "–"; else printf "%.2f (%d points)", (n * sxy - sx * sy) / (n * sxx - sx * sx), n }' "$tsv"
}
constant_plus_inverse() {  # source: least squares of sigma2 = a + b / I, and its largest misfit
  awk -F'\t' -v s="$1" 'NR > 1 && $1 == s { x = 1 / $4; y = $5; n++; sx += x; sy += y; sxx += x * x
      sxy += x * y; X[n] = x; Y[n] = y }
    END { if (n < 2) { print "–"; exit }
      b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
      for (i = 1; i <= n; i++) { d = (a + b * X[i] - Y[i]) / Y[i]; if (d < 0) d = -d; if (d > m) m = d }
      printf "%.3f + %.4f / I (largest misfit %.1f %%)", a, b, 100 * m }' "$tsv"
}
for s in Table_I ours_earlier_rows ours_registered; do
  echo "$s: slope $(slope $s 1) over all I, $(slope $s 0.1) for I <= 0.1; sigma_y^2(0) = $(constant_plus_inverse $s)"
done
"$build/bench/plot_table" "$tsv" "$figure" --x I --y sigma2y0 \
  --group source --logx --logy --title "sigma_y^2(0) = <(u_y^inst)^2>/(gdot d)^2 against I" \
  --xlabel "I" --ylabel "sigma_y^2(0)"
