#!/usr/bin/env bash
# The 2-D map C_b(dx, dy) (issue #16, item 7): the bulk layer (z 11.5) of the h = 20 state at
# 25 degrees, all six components, lags 0.02, 0.2 and 0.6 tau0, map within |dx|, |dy| <= 5 d.
#   bench/map.sh run [STEPS]   the run (default 100000 steps) in $CHUTECORR_RUNS/bench/map
#   bench/map.sh table         docs/figures/map_t25h20_*.svg (fitcorr plot's heat maps)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
steps=${2:-100000}
run_folder bench/map
case $what in
  run)
    private_copies
    "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" \
      -var start "$here/inputs/states/t25h20.data.gz" -var theta 25 -var h 20 -var run "$steps" \
      -var measure 1 -var lags "200 2000 6000" -var map 5 -var h5mode overwrite -var thermo 10000 \
      -var out t25h20 -log t25h20.log -screen none
    ;;
  table)
    rm -rf fig
    "$build/fitcorr" plot t25h20.h5 -o fig > /dev/null
    mkdir -p "$here/docs/figures"
    for f in map_lag1_x map_lag1_y map_lag1_z; do
      cp "fig/$f.svg" "$here/docs/figures/${f/map_lag1/map_t25h20_lag1}.svg"
      cp "fig/$f.csv" "$here/docs/figures/${f/map_lag1/map_t25h20_lag1}.csv"
    done
    ;;
esac
