#!/usr/bin/env bash
# The authors' base against ours. LAMMPS's own benchmark `bench/in.chute` (Grest is an author of
# both LAMMPS and the paper) ships `bench/data.chute`: a 26-degree chute whose 912 frozen type-2
# grains are a 20 d x 10 d tile repeated 2 x 2 (1.14 per d^2, centres spread over 1.18 d, every
# grain touching a neighbour: a slice of a dense packing). It is the one base of that group we can
# read. Two 20 d x 10 d scenes, h = 20 (4544 grains, half the paper's 9089), 25 degrees, the same
# Bagnold start (V = 9.2) and seed, STEPS steps (default 1.5e6; the two run at once), then 1e5
# measured steps at z = 11.5:
#   authors  the data.chute tile, shifted so that the top of its centres is at z = 0 (our zbase)
#   default  fix chute/base's own base (bcover 1, centres in a 1 d slab)
#   bench/authors_base.sh run [STEPS] | table
# The tile comes from bench/authors_tile.sh (LAMMPS_SOURCE_DIR or the cached source tree).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
steps=${2:-1500000}
run_folder bench/authors_base
common=(-var lx 20 -var ly 10 -var h 20 -var theta 25 -var seed 12345)
measure() {  # state out
  "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$1" "${common[@]}" \
    -var run 100000 -var measure 1 -var h5mode overwrite -var thermo 10000 -var lags "200 600 2000 6000" -var block 50 \
    -var out "$2" -log "$2.log" -screen none
}
case $what in
  run)
    private_copies
    "$here/bench/authors_tile.sh" authors_base.data
    head -1 authors_base.data
    for v in "authors:-var start authors_base.data" "default:"; do
      name=${v%%:*} extra=${v#*:}
      # shellcheck disable=SC2086  # $extra is a list of words on purpose
      ( "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" "${common[@]}" -var n 4544 \
          -var bagnold 9.2 -var run "$steps" -var thermo 10000 $extra -var out "eq_$name" \
          -log "eq_$name.log" -screen none &&
        measure "eq_$name.data" "$name" ) &
    done
    wait ;;
  table)
    tsv=$res/authors_base.tsv
    # vx_pile: <v_x> of the whole pile (origin-free) over the last 2.5e5 equilibration steps
    printf 'base\tbase_grains\tvx_pile\tphi_bulk\tvx\tvx_err\tgammadot\tI_bulk\tu2ix\tu2iy\tu2iz\n' > "$tsv"
    for name in authors default; do
      nb=$(awk '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == 2 { n++ } END { print n }' "eq_$name.data")
      pile=$(awk -v from="$((steps - 250000))" '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
        on && NF > 8 && $1 ~ /^[0-9]+$/ && $1 > from { v += $5; n++ } END { printf "%.3f", v / n }' "eq_$name.log")
      printf '%s\t%s\t%s\t%s\n' "$name" "$nb" "$pile" "$("$here/bench/csv_row.sh" "$name.h5" phi_bulk vx vx_err gammadot I_bulk u2ix u2iy u2iz)" >> "$tsv"
      cp "eq_$name.log" "$here/bench/validation/logs/authors_base_${name}_equil.log"
      cp "$name.log" "$here/bench/validation/logs/authors_base_${name}_prod.log"
    done
    cat "$tsv" ;;
esac
