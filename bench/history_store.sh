#!/usr/bin/env bash
# Cost of the history fix's snapshots per sample (issue #12, item 4): bench/history_store.in on
# NP ranks, bare (no compute) and with the history, alternating ROUNDS rounds; with
# BASELINE_PLUGIN=FILE (the plugin before a change) each round also runs that plugin. Prints
# LAMMPS's "Modify" time of each run and the history's share per sample in ms
# ((Modify - bare) / 2000 samples). Pause other jobs first (kill -STOP).
#   bench/history_store.sh [NP] [ROUNDS]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
np=${1:-1} rounds=${2:-3}
scratch_folder
lammps_command "$np"
modify() {  # PLUGIN HISTORY: the run's Modify time (s, average over ranks)
  "${lmp[@]}" -in "$here/bench/history_store.in" -var plugin "$1" -var history "$2" -log log.h \
    -screen none
  awk '/^Modify/ { print $3 }' log.h
}
printf 'round\tbare_s\thistory_s\tms_per_sample%s\n' "${BASELINE_PLUGIN:+	baseline_s	baseline_ms_per_sample}"
for (( i = 1; i <= rounds; i++ )); do
  bare=$(modify "$build/chuteplugin.so" 0)
  now=$(modify "$build/chuteplugin.so" 1)
  line=$(awk -v b="$bare" -v n="$now" 'BEGIN { printf "%.3f\t%.3f\t%.3f", b, n, (n - b) / 2 }')
  if [ -n "${BASELINE_PLUGIN:-}" ]; then
    before=$(modify "$BASELINE_PLUGIN" 1)
    line+=$(awk -v b="$bare" -v o="$before" 'BEGIN { printf "\t%.3f\t%.3f", o, (o - b) / 2 }')
  fi
  printf '%s\t%s\n' "$i" "$line"
done
