#!/usr/bin/env bash
# Hypothesis for the <v_x> excess: the paper's "9089 spheres" include its base, and its z = 0
# lies one diameter below the top of the base-grain centres (at the bottom of a 1 d substrate).
# Then its pile is thinner by the base's count, its layer "11.5" is 10.5 above our base top, and
# the depth below the surface (which sets the local gdot, <u^2>, I) is the same as ours.
# Test: from the equilibrated state of a row, remove as many of the topmost flowing grains as
# the base holds (9089 - 404 = 8685 at 25 degrees), equilibrate STEPS (default 1.5e6; resumable:
# bench/equilibrate.sh with its states outside git), then measure four layers at z = 10.0, 10.5,
# 11.0, 11.5 for 2e5 steps (bench/zscan.inc) and fit them.
#   bench/validation/base_count.sh ROW THETA [STEPS]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
val=$here/bench/validation
row=${1:?ROW} theta=${2:?THETA} steps=${3:-1500000}
name=${row}nb
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}
states=$runs/base_count/states
mkdir -p "$states"
if [ ! -f "$states/$name.data.gz" ]; then
  src=$here/inputs/states/$row.data.gz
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
fi
n=$(zcat "$states/$name.data.gz" | awk '/^Atoms/ { on = 1; next } /^Velocities/ { on = 0 } on && NF >= 7 && $2 == 1 { n++ } END { print n }')
echo "base_count.sh: $name has $n flowing grains"
STATES=$states "$here/bench/equilibrate.sh" "$name" "$theta" "$n" 0 "$steps" 1
prod=$runs/base_count/production/$name
mkdir -p "$prod" "$val/logs"
cd "$prod"
cp "$here/inputs/chute.in" chute.in
cp --remove-destination "$here/build/chuteplugin.so" chuteplugin.so
"$here/build/lmp" -in chute.in -var plugin "$prod/chuteplugin.so" -var start "$states/$name.data.gz" \
  -var theta "$theta" -var h 20 -var run 200000 -var thermo 10000 -var extra "$here/bench/zscan.inc" \
  -var zscan "10.0 10.5 11.0 11.5" -var out prod -log prod.log -screen none
cp prod.log "$val/logs/base_count_$name.prod.log"
for f in "$runs/$name"/log.chunk*; do cp "$f" "$val/logs/base_count_$name.equil.$(basename "$f" | sed 's/log.//').log"; done
for k in 1 2 3 4; do
  "$here/build/fitcorr" fit --format json --bootstrap 200 --seed 1 "prod.z$k.h5" > "$val/base_count_${name}_z$k.fit.json"
done
echo "base_count.sh: fits in $val/base_count_${name}_z*.fit.json"
