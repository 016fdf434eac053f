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
# The LAMMPS source tree: LAMMPS_SOURCE_DIR, else the one setup.sh unpacked into the cache.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
what=${1:?run or table}
steps=${2:-1500000}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/bench/authors_base
res=$here/bench/results
mkdir -p "$runs" "$res"
cd "$runs"
src=${LAMMPS_SOURCE_DIR:-$(ls -d "${XDG_CACHE_HOME:-$HOME/.cache}"/chutecorr/src/lammps-*/ 2>/dev/null | head -1)}
common=(-var lx 20 -var ly 10 -var h 20 -var theta 25 -var seed 12345)
measure() {  # state out
  "$here/build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$1" "${common[@]}" \
    -var run 100000 -var measure 1 -var thermo 10000 -var lags "200 600 2000 6000" -var block 50 \
    -var out "$2" -log "$2.log" -screen none
}
case $what in
  run)
    [ -f "$src/bench/data.chute" ] || { echo "no bench/data.chute in LAMMPS tree '$src'" >&2; exit 1; }
    cp "$here/inputs/chute.in" chute.in
    cp --remove-destination "$here/build/chuteplugin.so" chuteplugin.so
    # one 20 x 10 tile of the base (x < 20, y < 10), centres' top moved to z = 0, our density 6/pi
    awk '/^Atoms/ { on = 1; next } /^Velocities/ { on = 0 } on && NF >= 7 && $2 == 2 && $5 < 20 && $6 < 10' \
      "$src/bench/data.chute" > tile.txt
    zmax=$(awk 'NR == 1 || $7 > m { m = $7 } END { print m }' tile.txt)
    awk -v zmax="$zmax" 'BEGIN { n = 0 } { line[++n] = $0 } END {
        printf "chutecorr: base tile of LAMMPS bench/data.chute, top of centres at z = 0\n\n%d atoms\n2 atom types\n\n", n
        printf "0 20 xlo xhi\n0 10 ylo yhi\n-3 46 zlo zhi\n\nAtoms # sphere\n\n"
        for (i = 1; i <= n; i++) { split(line[i], f, " ")
          printf "%d 2 1 1.909859317102744 %.6f %.6f %.6f 0 0 0\n", i, f[5], f[6], f[7] - zmax } }' \
      tile.txt > authors_base.data
    echo "authors' tile: $(wc -l < tile.txt) grains, centres' top at $zmax before the shift"
    for v in "authors:-var start authors_base.data" "default:"; do
      name=${v%%:*} extra=${v#*:}
      # shellcheck disable=SC2086  # $extra is a list of words on purpose
      ( "$here/build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" "${common[@]}" -var n 4544 \
          -var bagnold 9.2 -var run "$steps" -var thermo 10000 $extra -var out "eq_$name" \
          -log "eq_$name.log" -screen none &&
        measure "eq_$name.data" "$name" ) &
    done
    wait ;;
  table)
    tsv=$res/authors_base.tsv
    printf 'base\tbase_grains\tphi_bulk\tvx\tvx_err\tgammadot\tI_bulk\tu2ix\tu2iy\tu2iz\n' > "$tsv"
    for name in authors default; do
      nb=$(awk '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == 2 { n++ } END { print n }' "eq_$name.data")
      printf '%s\t%s\t%s\n' "$name" "$nb" "$("$here/bench/csv_row.sh" "$name.h5" phi_bulk vx vx_err gammadot I_bulk u2ix u2iy u2iz)" >> "$tsv"
    done
    cat "$tsv" ;;
esac
