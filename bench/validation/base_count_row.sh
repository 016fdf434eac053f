#!/usr/bin/env bash
# The table row of a base-counted run (base_count.sh measure): the layer one diameter below the
# paper's z_layer becomes ROWnb.fit.json, and ROWnb.run.json records its equilibration (the
# parent row's steps plus those after the top grains were removed) for collect.sh.
#   bench/validation/base_count_row.sh ROW "Z1 Z2 ..." [PROD]   (the layers base_count.sh measured)
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
row=${1:?ROW} zscan=${2:?ZSCAN} prod=${3:-200000}
name=${row}nb
states=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/base_count/states
zpaper=$(jq -r --arg r "$row" '.rows[$r].z_layer' "$val/paper.json")
k=1 found=0
for z in $zscan; do
  if awk -v a="$z" -v b="$zpaper" 'BEGIN { exit !((a - (b - 1)) ^ 2 < 1e-12) }'; then
    cp "$val/base_count_${name}_z$k.fit.json" "$val/$name.fit.json"
    found=1
  fi
  k=$((k + 1))
done
[ $found = 1 ] || { echo "base_count_row.sh: no layer at z = $zpaper - 1 among $zscan" >&2; exit 2; }
nb_steps=$(cat "$states/$name.steps")
printf '{"name":"%s","equil_steps":%s,"equil_steps_base_count":%s,"prod_steps":%s,"seed":12345,"np":1}\n' \
  "$name" "$(( $(cat "$states/$name.parent_steps") + nb_steps ))" "$nb_steps" "$prod" > "$val/$name.run.json"
echo "base_count_row.sh: $name.fit.json (z = $zpaper - 1), $name.run.json"
