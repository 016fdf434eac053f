#!/usr/bin/env bash
# Does asking for less cost less? The share of the loop time spent in fixes and the computes they
# call (LAMMPS's "Modify" row), for chute/base alone and for the in-situ measurement with fewer
# components, fewer lags or a longer sampling interval. 1 rank, h = 20 state, 10000 timed steps
# after 20000 warm-up steps. Usage: bench/overhead_options.sh [steps]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
steps=${1:-10000}
scratch_folder
share() {
  "$build/lmp" -in "$here/bench/measure.in" -var start "$here/inputs/states/t25h20.data.gz" \
    -var run "$steps" -var warm 20000 -var plugin "$build/chuteplugin.so" "$@" -log log.o -screen none
  awk '/^Loop time/{t=$4} /^Modify +\|/{m=$5} END{printf "%.2f %%", 100*m/t}' log.o
}
base=$(share -var mode none)
echo "| measurement | Modify share of the loop |"
echo "|---|---|"
echo "| none (chute/base + nve/sphere) | $base |"
echo "| 6 components, 5 lags, every 100 | $(share -var mode insitu) |"
echo "| yy only, 5 lags, every 100 | $(share -var mode insitu -var comps yy) |"
echo "| 6 components, 1 lag (2000), every 100 | $(share -var mode insitu -var lags 2000) |"
echo "| 6 components, 5 lags, every 500 | $(share -var mode insitu -var every 500 -var lags '500 1000 2000 6000 20000') |"
echo "| 6 components, 5 lags, every 100, direct kernel | $(share -var mode insitu -var method direct) |"
rm -rf "$work"
