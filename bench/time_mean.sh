#!/usr/bin/env bash
# The time-averaged mean against the instantaneous one (issue #16, item 1; the paper's Figs. surf
# and surfgl, Sec. III.A): the surface layer (400 grains) of the h = 20 states at 21 and 23
# degrees, all six components, lags 0.02, 0.2 and 1 tau0, measured once with compute chute/corr
# mean time; fitcorr then reads the same run file both ways. The flattening is the tail level
# C(r)/C(0) averaged over r in [5, 8] d, and L/lambda, per component and mode.
#   bench/time_mean.sh run [STEPS]   the two runs (default 200000 steps each) in $CHUTECORR_RUNS
#   bench/time_mean.sh table         bench/results/time_mean.tsv, docs/figures/time_mean_*.svg
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
steps=${2:-200000}
run_folder bench/time_mean
case $what in
  run)
    private_copies
    for a in 21 23; do
      "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" \
        -var start "$here/inputs/states/t${a}h20.data.gz" -var theta "$a" -var h 20 \
        -var run "$steps" -var measure 1 -var layer surface -var lags "200 2000 10000" \
        -var mean time -var h5mode overwrite -var thermo 10000 -var out "t${a}h20" \
        -log "t${a}h20.log" -screen none
    done
    ;;
  table)
    tsv=$res/time_mean.tsv
    printf 'state\tmean\tlag_tau\tcomponent\tlambda\tL_over_lambda\ttail_C_over_C0\n' > "$tsv"
    for a in 21 23; do
      for m in instant time; do
        "$build/fitcorr" fit --format json --bootstrap 0 --mean "$m" "t${a}h20.h5" |
          jq -r --arg s "t${a}h20" --arg m "$m" '.r as $r | .lags[] | .lag_tau as $t |
            .components[] | .c as $c | [$s, $m, $t, .name, .lambda.value, .L_over_lambda,
            ([range(0; $r | length) | select($r[.] >= 5 and $r[.] <= 8) | $c[.] / $c[0]]
             | add / length)] | @tsv' >> "$tsv"
      done
      "$build/fitcorr" plot "t${a}h20.h5" -o "fig_t${a}_instant" > /dev/null
      "$build/fitcorr" plot "t${a}h20.h5" --mean time -o "fig_t${a}_time" > /dev/null
    done
    mkdir -p "$here/docs/figures"
    for a in 21 23; do for m in instant time; do
      cp "fig_t${a}_$m/corr_lag2.svg" "$here/docs/figures/time_mean_t${a}h20_$m.svg"
      cp "fig_t${a}_$m/corr_lag2.csv" "$here/docs/figures/time_mean_t${a}h20_$m.csv"
    done; done
    ;;
esac
