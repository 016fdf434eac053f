#!/usr/bin/env bash
# In-situ overhead as the ratio of whole runs (issue #12, item 4): the h = 20 state at 25 degrees,
# bare (fix chute/base + nve/sphere) against the full request (1 bulk layer, 6 components,
# 5 lags, every 100 steps, fix chute/h5 with its default profiles and histograms), alternating
# bare / measured, PAIRS pairs, STEPS steps each after 2000 warm-up steps, on NP ranks. Prints the
# ratio of each pair, the median and the range. Pause other jobs first (kill -STOP), timings need a
# quiet machine.
#   bench/overhead_ratio.sh [NP] [PAIRS] [STEPS]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
np=${1:-1} pairs=${2:-5} steps=${3:-20000}
scratch_folder
lammps_command "$np"
wall() {  # the loop time of the timed run (warm-up excluded)
  "${lmp[@]}" -in "$here/bench/measure.in" -var start "$here/inputs/states/t25h20.data.gz" \
    -var run "$steps" -var warm 2000 -var plugin "$build/chuteplugin.so" "$@" \
    -log log.o -screen none
  awk '/^Loop time/ { t = $4 } END { print t }' log.o
}
ratios=()
for (( i = 0; i < pairs; i++ )); do
  bare=$(wall -var mode none)
  measured=$(wall -var mode insitu)
  r=$(awk -v a="$measured" -v b="$bare" 'BEGIN { printf "%.4f", a / b }')
  ratios+=("$r")
  echo "pair $((i + 1)): bare $bare s, measured $measured s, ratio $r"
done
printf '%s\n' "${ratios[@]}" | sort -n | awk -v np="$np" '{ r[NR] = $1 } END {
  m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
  printf "NP %d: median ratio %.3f, range %.3f .. %.3f over %d pairs\n", np, m, r[1], r[NR], NR }'
