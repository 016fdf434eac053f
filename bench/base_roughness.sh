#!/usr/bin/env bash
# Base roughness: how much do the bulk numbers depend on the base? Three bases on 10 d x 10 d
# (h = 20, 25 degrees, Bagnold start V = 9.2, STEPS steps (default 1.5e6; the three run at once),
# then 1e5 measured steps at z = 11.5):
#   default  bcover 1 per d^2, centres in a 1 d slab (sealed: ~1.02 per d^2)
#   rough    centres spread over 1.5 d (sealed: ~1.2 per d^2): deeper pockets, taller bumps
#   smooth   bcover 0.75, centres in a 0.5 d slab: a flatter base
#   bench/base_roughness.sh run [STEPS] | table
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
steps=${2:-1500000}
run_folder bench/base
measure() {  # state out
  "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$1" -var lx 10 \
    -var ly 10 -var h 20 -var theta 25 -var run 100000 -var measure 1 -var h5mode overwrite -var thermo 10000 \
    -var lags "200 600 2000 6000" -var block 50 -var out "$2" -log "$2.log" -screen none
}
case $what in
  run)
    private_copies
    for v in "default:" "rough:bthick 1.5" "smooth:bthick 0.5 bcover 0.75"; do
      name=${v%%:*} kw=${v#*:}
      ( "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx 10 -var ly 10 \
          -var h 20 -var theta 25 -var bagnold 9.2 -var run "$steps" -var thermo 10000 \
          -var base "$kw" -var out "eq_$name" -log "eq_$name.log" -screen none &&
        measure "eq_$name.data" "$name" ) &
    done
    wait ;;
  table)
    tsv=$res/base_roughness.tsv
    printf 'base\tbase_grains_per_d2\tphi_bulk\tvx\tvx_err\tgammadot\tI_bulk\tu2ix\tu2iy\tu2iz\tlambda_yy\tlambda_yy_err\n' > "$tsv"
    for name in default rough smooth; do
      cover=$(grep -m1 "created .* base grains" "eq_$name.log" | sed 's/.*(\([0-9.]*\) per unit area).*/\1/')
      printf '%s\t%s\t%s\n' "$name" "$cover" "$("$here/bench/csv_row.sh" "$name.h5" phi_bulk vx vx_err gammadot I_bulk u2ix u2iy u2iz lambda_yy lambda_yy_err)" >> "$tsv"
    done
    cat "$tsv" ;;
esac
