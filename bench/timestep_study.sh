#!/usr/bin/env bash
# Timestep study: the equilibrated 25-degree h = 20 state at k_n = 2e5, run at dt = 0.5, 1, 2, 4
# x 1e-4 tau0 for the same simulated time (2 tau0 warm-up, then T tau0 measured with lags and
# sampling fixed in tau0), errors of phi_bulk, <v_x>, gdot and lambda_yy against dt = 0.5e-4.
#   bench/timestep_study.sh accuracy [T]   the runs (1 rank each, one after the other; ~12 core-min at T = 20)
#   bench/timestep_study.sh timing         steps/s per dt, 4000 steps each (pause other runs first)
#   bench/timestep_study.sh table          bench/results/timestep.tsv and docs/figures/timestep_error.svg
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?accuracy, timing or table}
T=${2:-20}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/bench/timestep
mkdir -p "$runs" "$res" "$here/docs/figures"
dts="0.5e-4 1e-4 2e-4 4e-4"
steps() { awk -v t="$1" -v dt="$2" 'BEGIN { printf "%d", t / dt + 0.5 }'; }
run_one() {  # dt run measure out [extra vars]
  local dt=$1 nrun=$2 measure=$3 out=$4
  local every lags
  every=$(steps 0.01 "$dt")
  lags="$(steps 0.02 "$dt") $(steps 0.06 "$dt") $(steps 0.2 "$dt") $(steps 0.6 "$dt") $(steps 2 "$dt")"
  "$build/lmp" -in "$runs/chute.in" -var plugin "$runs/chuteplugin.so" \
    -var start "$here/inputs/states/t25h20.data.gz" -var theta 25 -var h 20 -var dt "$dt" \
    -var warm "$(steps 2 "$dt")" -var run "$nrun" -var measure "$measure" -var every "$every" \
    -var lags "$lags" -var block 100 -var thermo 100000 -var out "$out" -log "$out.log" -screen none
}
cd "$runs"
# private copies: LAMMPS reads its input as it goes, and a rebuild must not touch a running plugin
# (--remove-destination: a new file, never one rewritten under a process that has it loaded —
# that ended two runs with SIGBUS/SIGSEGV)
if [ "$what" != table ]; then
  cp "$here/inputs/chute.in" "$runs/chute.in"
  cp --remove-destination "$build/chuteplugin.so" "$runs/chuteplugin.so"
fi
case $what in
  accuracy)
    for dt in $dts; do run_one "$dt" "$(steps "$T" "$dt")" 1 "dt$dt"; done ;;
  timing)
    for dt in $dts; do
      run_one "$dt" 4000 0 "time$dt"
      awk -v dt="$dt" '/^Loop time/ { n++; if (n == 2) printf "%s\t%.1f\n", dt, $9 / $4 }' "time$dt.log"
    done | tee "$res/timestep_timing.tsv" ;;
  table)
    tsv=$res/timestep.tsv
    printf 'dt\tsteps_per_tau\tsteps_s\tcore_s_per_tau\tphi_bulk\tvx\tgammadot\tlambda_yy\tlambda_yy_err\tu2iy\terr_phi\terr_vx\terr_gdot\terr_lambda\n' > "$tsv"
    ref=($("$here/bench/csv_row.sh" "dt0.5e-4.h5" phi_bulk vx gammadot lambda_yy))
    for dt in $dts; do
      r=($("$here/bench/csv_row.sh" "dt$dt.h5" phi_bulk vx gammadot lambda_yy lambda_yy_err u2iy))
      sps=$(awk -v dt="$dt" '$1 == dt { print $2 }' "$res/timestep_timing.tsv" 2>/dev/null || true)
      awk -v dt="$dt" -v sps="${sps:-nan}" -v p="${r[0]}" -v v="${r[1]}" -v g="${r[2]}" -v l="${r[3]}" \
        -v le="${r[4]}" -v u="${r[5]}" -v p0="${ref[0]}" -v v0="${ref[1]}" -v g0="${ref[2]}" -v l0="${ref[3]}" \
        'BEGIN { spt = 1 / dt; printf "%s\t%d\t%s\t%.1f\t%s\t%s\t%s\t%s\t%s\t%s\t%.4f\t%.4f\t%.4f\t%.4f\n", dt, spt, sps,
                 (sps == "nan" ? -1 : spt / sps), p, v, g, l, le, u, (p - p0) / p0, (v - v0) / v0, (g - g0) / g0, (l - l0) / l0 }' >> "$tsv"
    done
    "$build/bench/plot_table" "$tsv" "$here/docs/figures/timestep_error.svg" --x dt \
      --y err_phi,err_vx,err_gdot,err_lambda --logx \
      --title "timestep study (25 deg, h 20, k_n 2e5): relative error against dt = 0.5e-4" \
      --xlabel "dt / tau0" --ylabel "relative error"
    cat "$tsv" ;;
esac
