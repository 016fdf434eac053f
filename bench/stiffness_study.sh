#!/usr/bin/env bash
# Stiffness study: k_n = 2e3, 2e4, 2e5, 2e7 (mg/d) from the equilibrated 25-degree h = 20 state
# (made at 2e5), each with gamma_n = 50 sqrt(k_n / 2e5) (the paper's pairs 2e3/5, 2e5/50, 2e7/500)
# and the timestep it needs, dt = 1e-4 sqrt(2e5 / k_n) (the contact time scales as k_n^-1/2).
# After a warm-up (longer for soft grains, whose packing changes most) T tau0 are measured with
# lags fixed in tau0. The reference is the paper's 2e5 at dt 1e-4 (bench/timestep_study.sh's run).
#   bench/stiffness_study.sh accuracy [KN...]   the runs (default all), 1 rank, one after the other
# (k_n = 2e3 at h = 20 loses grains through the base, which is sealed against a 0.9 d probe: soft
# grains under 20 d of overburden squeeze through smaller gaps; docs/benchmarks.md)
#   bench/stiffness_study.sh timing       steps/s per k_n, 4000 steps each (pause other runs)
#   bench/stiffness_study.sh table        bench/results/stiffness.tsv, docs/figures/stiffness_*.svg
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?accuracy, timing or table}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/bench/stiffness
ref=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/bench/timestep/dt1e-4.h5
mkdir -p "$runs" "$res" "$here/docs/figures"
# k_n  warm-up tau0  measured tau0
cases="2e3 50 20
2e4 20 20
2e7 2 5"
steps() { awk -v t="$1" -v dt="$2" 'BEGIN { printf "%d", t / dt + 0.5 }'; }
dt_of() { awk -v k="$1" 'BEGIN { printf "%.4g", 1e-4 * sqrt(2e5 / k) }'; }
gamma_of() { awk -v k="$1" 'BEGIN { printf "%.4g", 50 * sqrt(k / 2e5) }'; }
run_one() {  # kn warm_tau run_steps measure out
  local kn=$1 dt every lags
  dt=$(dt_of "$kn")
  every=$(steps 0.01 "$dt")
  # lags in tau0 as the nearest multiples of the sampling interval (compute chute/layer needs them)
  lags=$(for t in 0.02 0.06 0.2 0.6 2; do awk -v t="$t" -v dt="$dt" -v e="$every" 'BEGIN { n = int(t / dt / e + 0.5); printf "%d ", (n < 1 ? 1 : n) * e }'; done)
  "$build/lmp" -in "$runs/chute.in" -var plugin "$runs/chuteplugin.so" \
    -var start "$here/inputs/states/t25h20.data.gz" -var theta 25 -var h 20 -var kn "$kn" \
    -var gamman "$(gamma_of "$kn")" -var dt "$dt" -var warm "$(steps "$2" "$dt")" -var run "$3" \
    -var measure "$4" -var every "$every" -var lags "$lags" -var block 100 -var thermo 100000 \
    -var out "$5" -log "$5.log" -screen none
}
cd "$runs"
if [ "$what" != table ]; then
  cp "$here/inputs/chute.in" "$runs/chute.in"
  cp "$build/chuteplugin.so" "$runs/chuteplugin.so"
fi
case $what in
  accuracy)
    shift
    while read -r kn warm T; do
      if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$kn"; then continue; fi
      run_one "$kn" "$warm" "$(steps "$T" "$(dt_of "$kn")")" 1 "kn$kn"
    done <<<"$cases" ;;
  timing)
    for kn in 2e3 2e4 2e5 2e7; do
      run_one "$kn" 0 4000 0 "time$kn"
      awk -v k="$kn" '/^Loop time/ { printf "%s\t%.1f\n", k, $9 / $4 }' "time$kn.log"
    done | tee "$res/stiffness_timing.tsv" ;;
  table)
    tsv=$res/stiffness.tsv
    printf 'kn\tgamman\tdt\tsteps_per_tau\tsteps_s\tcore_s_per_tau\tphi_bulk\tvx\tgammadot\tlambda_yy\tlambda_yy_err\terr_phi\terr_vx\terr_gdot\terr_lambda\n' > "$tsv"
    r0=($("$here/bench/csv_row.sh" "$ref" phi_bulk vx gammadot lambda_yy))
    for kn in 2e3 2e4 2e5 2e7; do
      f=kn$kn.h5; [ "$kn" = 2e5 ] && f=$ref
      [ -f "$f" ] || { printf '%s\tno run file (see kn%s.log)\n' "$kn" "$kn" >> "$tsv"; continue; }
      r=($("$here/bench/csv_row.sh" "$f" phi_bulk vx gammadot lambda_yy lambda_yy_err))
      sps=$(awk -v k="$kn" '$1 == k { print $2 }' "$res/stiffness_timing.tsv" 2>/dev/null || true)
      awk -v k="$kn" -v g="$(gamma_of "$kn")" -v dt="$(dt_of "$kn")" -v sps="${sps:-nan}" \
        -v p="${r[0]}" -v v="${r[1]}" -v gd="${r[2]}" -v l="${r[3]}" -v le="${r[4]}" \
        -v p0="${r0[0]}" -v v0="${r0[1]}" -v g0="${r0[2]}" -v l0="${r0[3]}" \
        'BEGIN { spt = 1 / dt; printf "%s\t%s\t%s\t%d\t%s\t%.1f\t%s\t%s\t%s\t%s\t%s\t%.4f\t%.4f\t%.4f\t%.4f\n", k, g, dt, spt, sps,
                 (sps == "nan" ? -1 : spt / sps), p, v, gd, l, le, (p - p0) / p0, (v - v0) / v0, (gd - g0) / g0, (l - l0) / l0 }' >> "$tsv"
    done
    "$build/bench/plot_table" "$tsv" "$here/docs/figures/stiffness_error_vs_cost.svg" \
      --x steps_per_tau --y err_phi,err_vx,err_gdot,err_lambda --logx \
      --title "stiffness study (25 deg, h 20): relative error against k_n = 2e5 vs steps per tau0" \
      --xlabel "steps per tau0 (1/dt)" --ylabel "relative error"
    cat "$tsv" ;;
esac
