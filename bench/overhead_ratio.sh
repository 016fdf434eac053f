#!/usr/bin/env bash
# In-situ overhead as the ratio of whole runs (issue #12, item 4): the h = 20 state at 25 degrees
# after 20 000 measured steps (every lag's history full, as in production),
# bare (fix chute/base + nve/sphere) against the full request (1 bulk layer, 6 components,
# 5 lags, every 100 steps, fix chute/h5 with its default profiles and histograms), alternating
# bare / measured, PAIRS pairs, STEPS steps each after 2000 warm-up steps, on NP ranks. Prints the
# ratio of each pair, the median and the range. Pause other jobs first (kill -STOP), timings need a
# quiet machine. With BASELINE_PLUGIN=FILE (e.g. a copy of the plugin before a change) every round
# also runs the measured case with that plugin, so that before and after alternate in one session.
#   bench/overhead_ratio.sh [NP] [PAIRS] [STEPS]      (PREP=N: the untimed first run, default 20000)
# MEASURE_VARS="-var every 200 -var fftol 1e-4" (bench/measure.in's variables) changes the request.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
np=${1:-1} pairs=${2:-5} steps=${3:-20000}
scratch_folder
lammps_command "$np"
plugin=$build/chuteplugin.so
# the lag history full from the first timed step, as in a production run: the state after 20 000
# measured steps (the longest lag), as a restart file (untimed)
"${lmp[@]}" -in "$here/bench/measure.in" -var start "$here/inputs/states/t25h20.data.gz" \
  -var run "${PREP:-20000}" -var plugin "$plugin" -var mode insitu ${MEASURE_VARS:-} -var save full.restart -log log.p \
  -screen none
wall() {  # the loop time of the timed run (warm-up excluded)
  "${lmp[@]}" -in "$here/bench/measure.in" -var restart full.restart \
    -var run "$steps" -var warm 2000 -var plugin "$plugin" "$@" \
    -log log.o -screen none
  awk '/^Loop time/ { t = $4 } END { print t }' log.o
}
ratios=() baseline_ratios=()
for (( i = 0; i < pairs; i++ )); do
  plugin=$build/chuteplugin.so
  bare=$(wall -var mode none)
  # shellcheck disable=SC2086
  measured=$(wall -var mode insitu ${MEASURE_VARS:-})
  r=$(awk -v a="$measured" -v b="$bare" 'BEGIN { printf "%.4f", a / b }')
  ratios+=("$r")
  line="pair $((i + 1)): bare $bare s, measured $measured s, ratio $r"
  if [ -n "${BASELINE_PLUGIN:-}" ]; then
    plugin=$BASELINE_PLUGIN
    # shellcheck disable=SC2086
    before=$(wall -var mode insitu ${MEASURE_VARS:-})
    rb=$(awk -v a="$before" -v b="$bare" 'BEGIN { printf "%.4f", a / b }')
    baseline_ratios+=("$rb")
    line+="; baseline plugin measured $before s, ratio $rb"
  fi
  echo "$line"
done
summary() {  # LABEL RATIO...: median and range
  local label=$1
  shift
  printf '%s\n' "$@" | sort -n | awk -v np="$np" -v what="$label" '{ r[NR] = $1 } END {
    m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
    printf "NP %d%s: median ratio %.3f, range %.3f .. %.3f over %d pairs\n", np, what, m, r[1], r[NR], NR }'
}
summary "" "${ratios[@]}"
[ -n "${BASELINE_PLUGIN:-}" ] && summary " (baseline plugin)" "${baseline_ratios[@]}"
exit 0
