#!/usr/bin/env bash
# lambda_yy against depth (issue #16, item 3; the paper's Fig. depth, Sec. III.B): the h = 20
# states at 23 and 25 degrees, one run each with bulk layers (+-0.5 d) from near the base to
# near the top (bench/zscan.inc, yy and xx) and the surface layer (400 grains), lambda_yy at
# strain 0.1 from each layer's own shear rate.
#   bench/depth.sh run [STEPS]   the two runs (default 200000 steps each) in $CHUTECORR_RUNS
#   bench/depth.sh table         bench/results/depth.tsv
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
steps=${2:-200000}
heights="1.5 3.5 5.5 7.5 9.5 13.5 15.5 17.5"  # and 11.5, the main layer
run_folder bench/depth
case $what in
  run)
    private_copies
    cp "$here/bench/zscan.inc" zscan.inc
    for a in 23 25; do
      "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" \
        -var start "$here/inputs/states/t${a}h20.data.gz" -var theta "$a" -var h 20 \
        -var run "$steps" -var measure 1 -var surface 1 -var h5mode overwrite -var thermo 10000 \
        -var extra zscan.inc -var zscan "$heights" -var out "t${a}h20" -log "t${a}h20.log" \
        -screen none
    done
    ;;
  table)
    tsv=$res/depth.tsv
    printf 'state\tlayer\tz_layer\tgammadot\tlambda_yy\tlambda_yy_err\textrapolated\n' > "$tsv"
    for a in 23 25; do
      for f in "t${a}h20".z*.h5 "t${a}h20.h5" "t${a}h20.surface.h5"; do
        layer=${f#t${a}h20}; layer=${layer%.h5}; layer=${layer#.}
        "$build/fitcorr" fit --format json --bootstrap 200 --seed 1 "$f" |
          jq -r --arg s "t${a}h20" --arg l "${layer:-main}" \
            '[$s, $l, .z_layer, .gammadot.value, .lambda_yy.value, .lambda_yy.err,
              .lambda_yy_extrapolated] | @tsv' >> "$tsv"
      done
    done
    { head -1 "$tsv"; tail -n +2 "$tsv" | sort -t$'\t' -k1,1 -k3,3n; } > "$tsv.sorted"
    mv "$tsv.sorted" "$tsv"
    mkdir -p "$here/docs/figures"
    "$build/bench/plot_table" "$tsv" "$here/docs/figures/lambda_yy_vs_depth.svg" --x z_layer \
      --y lambda_yy --err lambda_yy_err --group state \
      --title "lambda_yy (strain 0.1) against the layer's height, h = 20" \
      --xlabel "z_layer / d (the last point: the surface layer)" --ylabel "lambda_yy / d"
    cat "$tsv"
    ;;
esac
