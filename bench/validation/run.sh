#!/usr/bin/env bash
# Rerun one validation row (rows.txt) as a user would: equilibrate, produce, fit.
#   bench/validation/run.sh ROW            from scratch: a new scene, a Bagnold start, the row's
#                                          equilibration length (hours), production, fitcorr
#   bench/validation/run.sh ROW --state    production and fit from the committed state
#                                          inputs/states/ROW.data.gz (what the table reports)
# Options by environment: EQUIL, PROD (steps) override the row; NP ranks (default 1: on 2 cores
# two rows at once are faster than one row on two ranks); CHUTECORR_RUNS where restart files and
# run files go (default ~/chutecorr-runs, outside git); OUT where the small results land (default
# bench/validation/): ROW.fit.json (fitcorr fit), ROW.surface.fit.json, logs/ROW.*.log.
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
val=$here/bench/validation
out=${OUT:-$val}
row=${1:?usage: run.sh ROW [--state]}
mode=${2:-scratch}
line=$(awk -v r="$row" '$1 == r' "$val/rows.txt")
[ -n "$line" ] || { echo "run.sh: no row '$row' in $val/rows.txt" >&2; exit 2; }
read -r name theta h lx ly n bagnold zlayer surface equil prod seed <<<"$line"
equil=${EQUIL:-$equil} prod=${PROD:-$prod} np=${NP:-1}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}
mkdir -p "$out/logs"

if [ "$mode" = --state ]; then
  states=$here/inputs/states
else
  # from scratch: its own run and state folders, so that the committed state is not used
  export CHUTECORR_RUNS=$runs/scratch STATES=$runs/scratch/states
  states=$STATES
  LX=$lx LY=$ly "$here/bench/equilibrate.sh" "$name" "$theta" "$n" "$bagnold" "$equil" "$np"
fi
state=$states/$name.data.gz
[ -f "$state" ] || { echo "run.sh: no state $state" >&2; exit 2; }
equil_done=$(cat "$states/$name.steps")

prod_dir=${CHUTECORR_RUNS:-$runs}/production/$name
mkdir -p "$prod_dir"
cd "$prod_dir"
private_copies
lammps_command "$np"
# lags: 0.02 .. 2 tau0, with 1 tau0 for Appendix B and for eps = 0.1 at 21 deg (gdot ~ 0.1)
"${lmp[@]}" -in chute.in -var plugin "$prod_dir/chuteplugin.so" -var start "$state" -var theta "$theta" \
  -var h "$h" -var lx "$lx" -var ly "$ly" -var seed "$seed" -var run "$prod" -var measure 1 -var h5mode overwrite \
  -var zlayer "$zlayer" -var surface "$surface" -var lags "200 600 2000 6000 10000 20000" \
  -var block 100 -var thermo 10000 -var out prod -log prod.log -screen none
cp prod.log "$out/logs/$name.prod.log"
for f in "${CHUTECORR_RUNS:-$runs}/$name"/log.chunk* ; do [ -f "$f" ] && cp "$f" "$out/logs/$name.equil.$(basename "$f" | sed 's/log.//').log"; done
OUT=$out CHUTECORR_RUNS=${CHUTECORR_RUNS:-$runs} "$val/refit.sh" "$name"
printf '{"name":"%s","equil_steps":%s,"prod_steps":%s,"seed":%s,"np":%s}\n' \
  "$name" "$equil_done" "$prod" "$seed" "$np" > "$out/$name.run.json"
echo "run.sh: $name done; results in $out/$name.fit.json"
