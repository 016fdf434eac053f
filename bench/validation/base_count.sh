#!/usr/bin/env bash
# Hypothesis for the <v_x> excess: the paper's "9089 spheres" (17889 at h = 40) include its base,
# and its z = 0 lies one diameter below the top of the base-grain centres (at the bottom of a 1 d
# substrate). Then its pile is thinner by the base's count, its layer "11.5" is 10.5 above our base
# top, and the depth below the surface (which sets the local gdot, <u^2>, I) is about ours.
# Test: from the equilibrated state of a row, remove as many of the topmost flowing grains as the
# base holds (404 on our 20 d x 20 d base: 9089 -> 8685), equilibrate, and measure layers around
# the shifted z_layer.
#   bench/validation/base_count.sh make ROW            state ROWnb (outside git) from inputs/states/ROW
#   bench/validation/base_count.sh equil ROW THETA STEPS   resumable (bench/equilibrate.sh)
#   bench/validation/base_count.sh measure ROW THETA H "Z1 Z2 ..." [PROD]
#                                                      PROD steps (default 2e5), one run file and one
#                                                      fit per layer (bench/zscan.inc):
#                                                      bench/validation/base_count_ROWnb_zK.fit.json,
#                                                      and the row ROWnb (base_count_row.sh)
#   bench/validation/base_count.sh all ROW THETA [STEPS]   make + equil + measure at 10.0 ... 11.5
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
val=$here/bench/validation
what=${1:?make, equil, measure or all}
row=${2:?ROW}
name=${row}nb
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}
states=$runs/base_count/states
mkdir -p "$states"

make_state() {
  [ -f "$states/$name.data.gz" ] && return 0
  local src=$here/inputs/states/$row.data.gz nb cut
  atoms() { zcat "$src" | awk '/^Atoms/ { on = 1; next } /^Velocities/ { on = 0 } on && NF >= 7'; }
  nb=$(atoms | awk '$2 == 2' | wc -l)
  # z of the nb-th highest flowing grain: it and the ones above go
  cut=$(atoms | awk '$2 == 1 { print $7 }' | sort -g -r | sed -n "${nb}p")
  zcat "$src" | awk -v cut="$cut" -v nb="$nb" '
    /^[0-9]+ atoms$/ { print ($1 - nb) " atoms"; next }
    /^Atoms/ { sec = 1 } /^Velocities/ { sec = 2 }
    sec == 1 && NF >= 7 && $2 == 1 && $7 >= cut { drop[$1] = 1; next }
    sec == 2 && NF >= 4 && ($1 in drop) { next }
    { print }' | gzip > "$states/$name.data.gz"
  echo 0 > "$states/$name.steps"
  cp "$here/inputs/states/$row.steps" "$states/$name.parent_steps"
}
flowing() {
  zcat "$states/$name.data.gz" | awk '/^Atoms/ { on = 1; next } /^Velocities/ { on = 0 }
    on && NF >= 7 && $2 == 1 { n++ } END { print n }'
}
equil() {  # theta steps
  local n
  n=$(flowing)
  echo "base_count.sh: $name has $n flowing grains"
  STATES=$states "$here/bench/equilibrate.sh" "$name" "$1" "$n" 0 "$2" 1
}
measure() {  # theta h zscan [prod]
  local prod=$runs/base_count/production/$name k
  mkdir -p "$prod" "$val/logs"
  cd "$prod"
  private_copies
  "$build/lmp" -in chute.in -var plugin "$prod/chuteplugin.so" -var start "$states/$name.data.gz" \
    -var theta "$1" -var h "$2" -var run "${4:-200000}" -var thermo 10000 \
    -var extra "$here/bench/zscan.inc" -var zscan "$3" -var out prod -log prod.log -screen none
  cp prod.log "$val/logs/base_count_$name.prod.log"
  for f in "$runs/$name"/log.chunk*; do
    cp "$f" "$val/logs/base_count_$name.equil.$(basename "$f" | sed 's/log.//').log"
  done
  k=1
  for z in $3; do
    "$build/fitcorr" fit --format json --bootstrap 200 --seed 1 "prod.z$k.h5" \
      > "$val/base_count_${name}_z$k.fit.json"
    k=$((k + 1))
  done
  echo "base_count.sh: fits in $val/base_count_${name}_z*.fit.json"
  "$val/base_count_row.sh" "$row" "$3" "${4:-200000}"
}

case $what in
  make) make_state ;;
  equil) make_state; equil "${3:?THETA}" "${4:?STEPS}" ;;
  measure) measure "${3:?THETA}" "${4:?H}" "${5:?ZSCAN}" "${6:-200000}" ;;
  all) make_state; equil "${3:?THETA}" "${4:-1500000}"; measure "$3" 20 "10.0 10.5 11.0 11.5" ;;
  *) echo "base_count.sh: unknown command $what" >&2; exit 2 ;;
esac
