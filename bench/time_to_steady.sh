#!/usr/bin/env bash
# Time to steady state from rest against the Bagnold start: a 10 d x 10 d, h = 20 scene at 25
# degrees (the same seed, a quarter of the paper's base, 4x cheaper) run for STEPS steps from
# rest and from the Bagnold profile V = 9.2 (the surface speed that matches the paper's <v_x> at
# z = 11.5): when does the kinetic energy per grain (10-sample running mean, 1e5 steps) reach 90 %
# and 95 % of the level the Bagnold run ends at, and stay there?
#   bench/time_to_steady.sh run [STEPS]    both runs, one after the other (default 3e6 steps)
#   bench/time_to_steady.sh table          bench/results/time_to_steady.tsv, docs/figures/time_to_steady.svg
# BAGNOLD_LOG=FILE takes the Bagnold series from another log of the same scene (e.g. the default
# base of bench/base_roughness.sh: same seed, base and start, so the same trajectory).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
nsteps=${2:-3000000}
run_folder bench/steady
mkdir -p "$here/docs/figures"
case $what in
  run)
    private_copies
    for start in rest bagnold; do
      v=0; [ $start = bagnold ] && v=9.2
      "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx 10 -var ly 10 \
        -var h 20 -var theta 25 -var bagnold $v -var run "$nsteps" -var thermo 10000 \
        -var out $start -log $start.log -screen none
    done ;;
  table)
    for start in rest bagnold; do
      log=$start.log
      [ $start = bagnold ] && [ -n "${BAGNOLD_LOG:-}" ] && log=$BAGNOLD_LOG
      awk '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 } on && NF > 8 && $1 ~ /^[0-9]+$/ { print $1 * 1e-4, $7 }' "$log" > $start.ke
    done
    # reference level: the mean of the last 10 samples of the Bagnold run (the further along;
    # PLATEAU=KE overrides); the time each start needs until its 10-sample running mean reaches
    # 90 % and 95 % of it
    plateau=${PLATEAU:-$(tail -10 bagnold.ke | awk '{ s += $2 } END { print s / NR }')}
    tsv=$res/time_to_steady.tsv
    printf 'start\treference_ke\tt90_tau\tt95_tau\tfinal_t_tau\tfinal_ke\n' > "$tsv"
    for start in rest bagnold; do
      awk -v p="$plateau" -v s=$start '{ t[NR] = $1; k[NR] = $2 } END {
        # the time after which the running mean stays at or above the level
        t90 = -1; t95 = -1
        for (i = 10; i <= NR; i++) { m = 0; for (j = i - 9; j <= i; j++) m += k[j]; m /= 10
          if (m < 0.90 * p) t90 = -1; else if (t90 < 0) t90 = t[i]
          if (m < 0.95 * p) t95 = -1; else if (t95 < 0) t95 = t[i] }
        printf "%s\t%.2f\t%s\t%s\t%.0f\t%.2f\n", s, p, (t90 < 0 ? "not reached" : t90), (t95 < 0 ? "not reached" : t95), t[NR], k[NR] }' $start.ke >> "$tsv"
    done
    { echo "t_tau ke_rest ke_bagnold"
      awk 'FNR == NR { r[$1] = $2; t[$1] = 1; next } { b[$1] = $2; t[$1] = 1 }
           END { for (k in t) print k, (k in r ? r[k] : "nan"), (k in b ? b[k] : "nan") }' \
        rest.ke bagnold.ke | sort -g; } > "$res/time_to_steady_series.tsv"
    "$build/bench/plot_table" "$res/time_to_steady_series.tsv" "$here/docs/figures/time_to_steady.svg" \
      --x t_tau --y ke_rest,ke_bagnold --title "kinetic energy per grain, 25 deg, h 20 (10 d x 10 d): from rest and from Bagnold" \
      --xlabel "t / tau0" --ylabel "KE per grain (m g d)"
    cat "$tsv" ;;
esac
