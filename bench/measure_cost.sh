#!/usr/bin/env bash
# The in-situ measurement's cost per sample (issue #12, item 4), from LAMMPS's own timers: the
# "Modify" + "Comm" time (average over ranks; Comm holds the atom sorting and the exchange, where
# the history's per-atom callbacks run) of the full request (bench/measure.in -var mode insitu:
# 1 bulk layer, 6 components, 5 lags, every 100 steps, fix chute/h5 with profiles and
# histograms) minus that of the bare run (fix chute/base + nve/sphere), per sample, and as a
# share of the bare loop time between two samples. The whole-run ratios of overhead_ratio.sh
# carry this VM's +-5 % between runs of one input; the timer difference does not carry the pair
# and neighbour times. Same start as
# overhead_ratio.sh (the 25-degree h = 20 state after 20 000 measured steps: every lag's history
# full). Alternates bare / measured (/ BASELINE_PLUGIN=FILE measured) in every round. Pause other
# jobs first (kill -STOP).
#   bench/measure_cost.sh [NP] [ROUNDS] [STEPS]     (MEASURE_VARS: as overhead_ratio.sh)
# PROCS: the ranks' grid of every run (default "1 * 1", inputs/chute.in's split across the flow).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
np=${1:-1} rounds=${2:-5} steps=${3:-10000}
procs=${PROCS:-1 * 1}
every=100
scratch_folder
lammps_command "$np"
# shellcheck disable=SC2086
"${lmp[@]}" -in "$here/bench/measure.in" -var start "$here/inputs/states/t25h20.data.gz" \
  -var run "${PREP:-20000}" -var plugin "$build/chuteplugin.so" -var mode insitu ${MEASURE_VARS:-} \
  -var procs "$procs" -var save full.restart -log log.p -screen none
timers() {  # PLUGIN MODE...: "Modify+Comm loop" seconds of the timed run (warm-up excluded)
  local plugin=$1
  shift
  "${lmp[@]}" -in "$here/bench/measure.in" -var restart full.restart -var run "$steps" \
    -var warm 2000 -var plugin "$plugin" -var procs "$procs" "$@" -log log.t -screen none
  awk '/^Loop time/ { loop = $4 } /^(Modify|Comm) / { t += $5 } END { print t, loop }' log.t
}
samples=$((steps / every))
printf 'round\tbare_modify_comm_s\tbare_loop_s\tmeasured_modify_comm_s\tms_per_sample\tshare%s\n' \
  "${BASELINE_PLUGIN:+	baseline_modify_comm_s	baseline_ms_per_sample	baseline_share}"
for (( i = 1; i <= rounds; i++ )); do
  read -r bm bl < <(timers "$build/chuteplugin.so" -var mode none)
  # shellcheck disable=SC2086
  read -r mm _ < <(timers "$build/chuteplugin.so" -var mode insitu ${MEASURE_VARS:-})
  cost() {  # MODIFY: ms per sample and share of the bare loop between samples
    awk -v m="$1" -v b="$bm" -v l="$bl" -v n="$samples" \
      'BEGIN { printf "%.3f\t%.4f", (m - b) / n * 1e3, (m - b) / l }'
  }
  line="$i	$bm	$bl	$mm	$(cost "$mm")"
  if [ -n "${BASELINE_PLUGIN:-}" ]; then
    # shellcheck disable=SC2086
    read -r om _ < <(timers "$BASELINE_PLUGIN" -var mode insitu ${MEASURE_VARS:-})
    line+="	$om	$(cost "$om")"
  fi
  printf '%s\n' "$line"
done
