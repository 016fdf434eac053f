#!/usr/bin/env bash
# The chutecorr pipeline end to end, in about three minutes on 2 cores:
#   1. a new rough-base chute scene from rest: watch the flow develop (fix chute/base columns);
#   2. a production run from the equilibrated 25-degree, h = 20 state in inputs/states/, with
#      the in-situ measurement writing a run file (fix chute/h5);
#   3. fitcorr: correlation lengths, Table I and the figures.
# Output goes to build/demo/. Run through ./setup.sh demo (which builds everything first).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${DEMO_DIR:-$here/build/demo}
lmp=$here/build/lmp
plugin=$here/build/chuteplugin.so
np=${NP:-2}
mkdir -p "$out"
cd "$out"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --oversubscribe -np "$np")
start=$(date +%s)

echo "== 1. a new chute scene (12 d x 12 d, h = 8, theta = 25) from rest, 40000 steps"
"${mpi[@]}" "$lmp" -in "$here/inputs/chute.in" -var plugin "$plugin" -var lx 12 -var ly 12 -var h 8 \
  -var theta 25 -var run 40000 -var thermo 5000 -var window 10 -var out scene -log scene.log -screen none
echo "   step    h      N_flow  <v_x>   u/sqrt(gh)  KE/grain  state (1 steady 2 accelerating 3 decelerating 4 stopped)"
awk '/^ *Step/{on=1; next} /^Loop/{on=0} on && NF>8 && $1 ~ /^[0-9]+$/ {printf "  %6d %6.2f %7d %7.3f %9.4f %9.4f  %d\n", $1, $3, $4, $5, $6, $7, $10}' scene.log

state=$here/inputs/states/t25h20.data.gz
if [ ! -f "$state" ]; then
  echo "no equilibrated state $state; run bench/equilibrate.sh first" >&2
  exit 1
fi
echo "== 2. production from $state: 60000 steps with the measurement (bulk layer at z = 11.5)"
"${mpi[@]}" "$lmp" -in "$here/inputs/chute.in" -var plugin "$plugin" -var start "$state" \
  -var theta 25 -var h 20 -var run 60000 -var measure 1 -var zlayer 11.5 \
  -var lags "200 600 2000 6000" -var block 50 -var out production -var h5mode overwrite -log production.log -screen none
grep -A1 "^Loop time" production.log | head -2

echo "== 3. fitcorr"
"$here/build/fitcorr" fit production.h5 --bootstrap 100
"$here/build/fitcorr" table production.h5 --format md -o table.md --bootstrap 100
cat table.md
"$here/build/fitcorr" plot production.h5 -o figures --bootstrap 0 > figures.txt
echo "figures in $out/figures:"
sed 's/^/  /' figures.txt
echo "demo done in $(( $(date +%s) - start )) s; output in $out"
