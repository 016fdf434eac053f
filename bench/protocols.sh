#!/usr/bin/env bash
# Equilibration protocols against the Bagnold start (issue #12, items 2 and 3), on the reference
# scene of the 25-degree h = 20 row: 20 d x 20 d, 9089 flowing grains on fix chute/base's own base,
# seed 12345. The reference is that row's own equilibration (bench/validation/logs/t25h20.equil.*:
# the Bagnold start with V = 9.2 from the paper's <v_x>, 4.08e6 steps) and its measured production
# (bench/validation/t25h20.fit.json). Protocols, each one inputs/chute.in variable:
#   rheology   -var rheology 1: the Bagnold profile at the speed the mu(I) law of the committed rows
#              predicts (bench/rheology_fit.sh), no knowledge of the row's own <v_x>
#   fast       -var fast 100: the reference's start, its first 100 tau0 at 4 dt
#   continue   -var start inputs/states/t26h20.data.gz -var theta 25: the 26-degree state
#   tile       -var replicate 2: a 10 d x 10 d pile (2272 grains, mu(I) start) run TILE_STEPS,
#              then tiled 2 x 2 (9088 grains) and relaxed; its small-pile steps cost a quarter
#   tile_stationary  the same from the 10 d x 10 d pile of "small" (after 5e6 steps), relaxed 2e5
#   tile_long  that tiled pile after its 2e5-step relaxation, relaxed 6e5 more (8e5 = 80 tau0 in
#              all, the columns' replica spacing): a too-short relaxation or the small box
# Each runs RUN steps at dt (after the fast stage; after tiling), then a measured replica of
# MEASURE steps (1 bulk layer, 6 components, 5 lags, every 100: the columns' replica), fitted.
#   bench/protocols.sh run [PROTOCOL ...]   (resumable: a finished protocol is skipped)
#   bench/protocols.sh table                 bench/results/protocols.tsv and protocols_final.tsv
#   bench/protocols.sh small                 10 d x 10 d piles from the mu(I) and the Bagnold start,
#              SMALL_STEPS each (default 5e6): the slow mode at a quarter of the cost
#   bench/protocols.sh extend [STEPS]        the two ends of the comparison run on (default 2e6
#              steps each, then a measured replica): the mu(I) pile from its state after RUN steps
#              (rheology.data), and the reference from its committed state after 4e6 steps
#              (inputs/states/t25h20.data.gz); the table then gives each one's stationarity verdict
#              (bench/validation/stationarity.py) over its whole series, steps counted from its start
# "Within the reference's scatter": the reference level of h, <v_x> and the kinetic energy per
# grain is the mean over its last 1e6 steps and its scatter the standard deviation of the ten
# 1e5-step block means there; a run is within from the first step after which every 1e5-step
# mean of all three stays within the band to the run's end, the band being two scatters or 1 % of
# the level, whichever is wider (1 %: the registered stationarity limit, docs/validation.md item 7;
# the reference itself still drifts by ~0.6 % in <v_x> over its last 1e6 steps).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
mode=${1:-table}
[ $# -gt 0 ] && shift
run=${RUN:-600000} measure=${MEASURE:-200000} tile_steps=${TILE_STEPS:-1200000}
protocols=("$@")
[ ${#protocols[@]} -gt 0 ] || protocols=(rheology fast continue tile)
run_folder bench/protocols
thermo_series() {  # LOG...: step h vx ke, in the order given, one line per thermo row
  for f in "$@"; do
    awk '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 } on && NF > 8 && $1 ~ /^[0-9]+$/ { print $1, $3, $5, $7 }' "$f"
  done
}
# replica NAME: the measured replica from NAME.restart (the columns' request), fitted; NAME done
replica() {
  "$build/lmp" "${common[@]}" -var restart "$1.restart" -var measure 1 -var h5mode overwrite \
    -var run "$measure" -var out "$1.rep" -log "$1.rep.log"
  "$build/fitcorr" fit "$1.rep.h5" --format json > "$1.rep.fit.json"
  rm -f "$1".restart* "$1.rep.restart"* "$1.rep.data"
  touch "$1.done"
}
if [ "$mode" = run ]; then
  [ -f chute.in ] || private_copies
  # (the grain count is not among the common words: LAMMPS keeps a variable's first -var, and
  # the tile's small pile has its own)
  common=(-in chute.in -var plugin "$runs/chuteplugin.so" -var theta 25 -var h 20 -var thermo 10000
    -screen none)
  for p in "${protocols[@]}"; do
    [ -f "$p.done" ] && continue
    case $p in
      rheology) "$build/lmp" "${common[@]}" -var n 9089 -var rheology 1 -var run "$run" -var restartevery "$run" -var out "$p" -log "$p.log" ;;
      fast) "$build/lmp" "${common[@]}" -var n 9089 -var bagnold 9.2 -var fast 100 -var run "$run" -var restartevery "$run" -var out "$p" -log "$p.log" ;;
      continue) "$build/lmp" "${common[@]}" -var n 9089 -var start "$here/inputs/states/t26h20.data.gz" -var run "$run" \
          -var restartevery "$run" -var out "$p" -log "$p.log" ;;
      tile)
        [ -f tile_small.data ] || "$build/lmp" "${common[@]}" -var lx 10 -var ly 10 -var n 2272 -var rheology 1 \
          -var run "$tile_steps" -var out tile_small -log tile_small.log
        "$build/lmp" "${common[@]}" -var n 9088 -var start tile_small.data -var replicate 2 -var run "$run" \
          -var restartevery "$run" -var out "$p" -log "$p.log" ;;
      tile_stationary)
        # the 10 d x 10 d mu(I) pile of "small" (stationary by the verdict), tiled and relaxed 2e5
        "$build/lmp" "${common[@]}" -var n 9088 -var start small_rheology.data -var replicate 2 -var run 200000 \
          -var restartevery 200000 -var out "$p" -log "$p.log" ;;
      tile_long)
        # tile_stationary's state at the end of its relaxation (before its replica), 6e5 more
        "$build/lmp" "${common[@]}" -var n 9088 -var start tile_stationary.data -var run 600000 \
          -var restartevery 600000 -var out "$p" -log "$p.log" ;;
      *) echo "protocols.sh: unknown protocol $p" >&2; exit 2 ;;
    esac
    replica "$p"
  done
  exit 0
fi
if [ "$mode" = small ]; then
  # the slow mode on a quarter of the base: 10 d x 10 d (2272 grains, 4x cheaper a step), from the
  # mu(I) start and from the reference's Bagnold start, SMALL_STEPS each (default 5e6), to see
  # whether both reach one stationary state and when the registered verdict says so
  small=${SMALL_STEPS:-5000000}
  common=(-in chute.in -var plugin "$runs/chuteplugin.so" -var theta 25 -var h 20 -var thermo 10000
    -screen none -var lx 10 -var ly 10 -var n 2272)
  for p in small_rheology small_bagnold; do
    [ -f "$p.done" ] && continue
    start=(-var rheology 1)
    [ $p = small_bagnold ] && start=(-var bagnold 9.2)
    "$build/lmp" "${common[@]}" "${start[@]}" -var run "$small" -var out "$p" -log "$p.log"
    touch "$p.done"
  done
  exit 0
fi
if [ "$mode" = extend ]; then
  ext=${1:-2000000}
  common=(-in chute.in -var plugin "$runs/chuteplugin.so" -var theta 25 -var h 20 -var n 9089
    -var thermo 10000 -screen none)
  for p in rheology reference; do
    [ -f "${p}_ext.done" ] && continue
    from=rheology.data
    [ $p = reference ] && from=$here/inputs/states/t25h20.data.gz
    "$build/lmp" "${common[@]}" -var start "$from" -var run "$ext" -var restartevery "$ext" \
      -var out "${p}_ext" -log "${p}_ext.log"
    replica "${p}_ext"
  done
  exit 0
fi
# table
val=$here/bench/validation
thermo_series "$val"/logs/t25h20.equil.chunk{0..8}.log > reference.series
read -r level_h level_vx level_ke sc_h sc_vx sc_ke < <(awk '{ s[NR] = $1; h[NR] = $2; v[NR] = $3; k[NR] = $4 } END {
  last = s[NR]
  for (b = 0; b < 10; b++) { lo = last - 1e6 + b * 1e5; hi = lo + 1e5; n = 0; H = V = K = 0
    for (i = 1; i <= NR; i++) if (s[i] > lo && s[i] <= hi) { n++; H += h[i]; V += v[i]; K += k[i] }
    bh[b] = H / n; bv[b] = V / n; bk[b] = K / n; mh += bh[b] / 10; mv += bv[b] / 10; mk += bk[b] / 10 }
  for (b = 0; b < 10; b++) { qh += (bh[b] - mh) ^ 2 / 9; qv += (bv[b] - mv) ^ 2 / 9; qk += (bk[b] - mk) ^ 2 / 9 }
  print mh, mv, mk, sqrt(qh), sqrt(qv), sqrt(qk) }' reference.series)
# within(SERIES, OFFSET): the first step (plus OFFSET, steps run before the series) from which every
# 1e5-step running mean (10 rows) of h, vx, ke stays within the band around the reference level
within() {
  awk -v lh="$level_h" -v lv="$level_vx" -v lk="$level_ke" -v sh="$sc_h" -v sv="$sc_vx" -v sk="$sc_ke" -v off="$2" '
    function band(sc, level) { return 2 * sc > 0.01 * level ? 2 * sc : 0.01 * level }
    { s[NR] = $1; h[NR] = $2; v[NR] = $3; k[NR] = $4 }
    END { first = -1
      for (i = 10; i <= NR; i++) { H = V = K = 0; for (j = i - 9; j <= i; j++) { H += h[j]; V += v[j]; K += k[j] }
        ok = (H / 10 - lh) ^ 2 <= band(sh, lh) ^ 2 && (V / 10 - lv) ^ 2 <= band(sv, lv) ^ 2 && (K / 10 - lk) ^ 2 <= band(sk, lk) ^ 2
        if (!ok) first = -1; else if (first < 0) first = s[i] - s[1] + 10000 }
      if (first < 0) print "never"; else print first + off }' "$1"
}
loop_time() { awk '/^Loop time of/ { t += $4 } END { printf "%.0f", t }' "$@"; }
tsv=$res/protocols.tsv
{
  printf 'protocol\tsteps_run\tsmall_pile_steps\tsteps_to_within_scatter\tlast_1e5_h\tlast_1e5_vx\tlast_1e5_ke\tloop_seconds\n'
  printf 'reference_level\t-\t-\t-\t%.4f\t%.4f\t%.3f\t-\n' "$level_h" "$level_vx" "$level_ke"
  printf 'reference_scatter\t-\t-\t-\t%.4f\t%.4f\t%.3f\t-\n' "$sc_h" "$sc_vx" "$sc_ke"
  printf 'bagnold\t%s\t0\t%s\t-\t-\t-\t-\n' "$(tail -1 reference.series | cut -d' ' -f1)" "$(within reference.series 0)"
  for p in rheology fast continue tile; do
    [ -f "$p.done" ] || continue
    thermo_series "$p.log" > "$p.series"
    small=0 secs=$(loop_time "$p.log")
    if [ "$p" = tile ]; then small=$(tail -1 <(thermo_series tile_small.log) | cut -d' ' -f1); secs=$(( secs + $(loop_time tile_small.log) )); fi
    steps=$(tail -1 "$p.series" | cut -d' ' -f1)
    last=$(tail -10 "$p.series" | awk '{ H += $2; V += $3; K += $4 } END { printf "%.4f\t%.4f\t%.3f", H / NR, V / NR, K / NR }')
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$p" "$steps" "$small" "$(within "$p.series" 0)" "$last" "$secs"
  done
} > "$tsv"
cat "$tsv"
# the extended series: one continuing series each (steps shifted to count from the start), the
# registered verdict over it, and the first end step at which the verdict would have said stationary
shifted_log() {  # OFFSET LOG...: a thermo log whose steps start at OFFSET
  local off=$1; shift
  echo "Step Atoms h n vx x ke y"
  thermo_series "$@" | awk -v o="$off" '{ printf "%d 0 %s 0 %s 0 %s 0\n", $1 + o, $2, $3, $4 }'
  echo "Loop time"
}
last_levels() {  # LOG (shifted_log's): the means of h, vx, ke over its last 1e6 steps
  awk '/^[0-9]/ { s[NR] = $1; h[NR] = $3; v[NR] = $5; k[NR] = $7; n = NR } END {
    for (i = 1; i <= n; i++) if (s[i] > s[n] - 1e6) { m++; H += h[i]; V += v[i]; K += k[i] }
    printf "%.4f\t%.4f\t%.3f", H / m, V / m, K / m }' "$1"
}
ver=$res/protocols_verdicts.tsv
if [ -f rheology_ext.done ] && [ -f reference_ext.done ]; then
  { shifted_log 0 rheology.log | sed '$d'; shifted_log "$run" rheology_ext.log | sed 1d; } > rheology_whole.log
  { shifted_log 0 "$val"/logs/t25h20.equil.chunk{0..8}.log | sed '$d'; shifted_log 4000000 reference_ext.log | sed 1d; } > reference_whole.log
  wholes=(rheology reference)
  for p in small_rheology small_bagnold; do
    [ -f "$p.done" ] && shifted_log 0 "$p.log" > "${p}_whole.log" && wholes+=("$p")
  done
  {
    printf 'series\tlast_step\tverdict\tdrift_h\tdrift_vx\tdrift_ke\tfirst_stationary_end_step\tlast_1e6_h\tlast_1e6_vx\tlast_1e6_ke\n'
    for p in "${wholes[@]}"; do
      python3 "$val/stationarity.py" --json "$p.verdict.json" "${p}_whole.log" > /dev/null
      first=$(python3 "$val/stationarity.py" --first-stationary "${p}_whole.log")
      last=$(last_levels "${p}_whole.log")
      jq -r --arg p "$p" --arg first "$first" --arg last "$last" '[$p, .last_step, .verdict, .h.drift, .vx.drift, .ke.drift, $first, $last] | @tsv' "$p.verdict.json" | sed 's/\\t/\t/g'  # (@tsv escapes the tabs of $last)
    done
  } > "$ver"
  cat "$ver"
fi
# the series for the figure: <v_x> and the kinetic energy against the cost in 20 d x 20 d steps
# (the tile's small-pile steps count a quarter; the fast stage's steps as steps)
series=$res/protocols_series.tsv
{
  printf 'protocol\tsteps\tvx\tke\n'
  awk '{ printf "bagnold\t%d\t%s\t%s\n", $1, $3, $4 }' reference.series
  [ -f reference_ext.done ] && thermo_series reference_ext.log | awk '{ printf "bagnold\t%d\t%s\t%s\n", $1 + 4000000, $3, $4 }'
  for p in small_rheology small_bagnold; do
    [ -f "$p.done" ] && thermo_series "$p.log" | awk -v p=$p '{ printf "%s\t%d\t%s\t%s\n", p, $1 / 4, $3, $4 }'
  done
  for p in rheology fast continue tile; do
    [ -f "$p.done" ] || continue
    off=0
    if [ $p = tile ]; then
      thermo_series tile_small.log | awk '{ printf "tile\t%d\t%s\t%s\n", $1 / 4, $3, $4 }'
      off=$(( $(tail -1 <(thermo_series tile_small.log) | cut -d' ' -f1) / 4 ))
    fi
    thermo_series "$p.log" | awk -v p=$p -v o=$off '{ printf "%s\t%d\t%s\t%s\n", p, $1 + o, $3, $4 }'
    [ $p = rheology ] && [ -f rheology_ext.done ] && thermo_series rheology_ext.log | awk -v o="$run" '{ printf "rheology\t%d\t%s\t%s\n", $1 + o, $3, $4 }'
  done
} > "$series"
if [ -x "$build/bench/plot_table" ]; then
  "$build/bench/plot_table" "$series" "$here/docs/figures/protocols_vx.svg" --x steps --y vx --group protocol \
    --title "25°, h 20: the pile's <v_x> from each start" --xlabel "steps (20 d x 20 d equivalent)" --ylabel "<v_x> (sqrt(g d))"
fi
# the end states' measured replicas against the reference production (bootstrap bars)
fin=$res/protocols_final.tsv
{
  printf 'protocol\tphi_bulk\tvx\tgammadot\tu2x\tu2y\tu2z\tlambda_yy\n'
  for f in "$val/t25h20.fit.json" $(for p in rheology fast continue tile rheology_ext reference_ext tile_stationary tile_long; do
      [ -f "$p.done" ] && echo "$p.rep.fit.json"; done); do
    name=$(basename "$f" .fit.json); name=${name%.rep}; [ "$name" = t25h20 ] && name=reference
    jq -r --arg n "$name" 'def ve($x): "\($x.value) ± \($x.err)";
      [$n, ve(.phi_bulk), ve(.vx), ve(.gammadot),
       "\(.u2_inst.value[0]) ± \(.u2_inst.err[0])", "\(.u2_inst.value[1]) ± \(.u2_inst.err[1])",
       "\(.u2_inst.value[2]) ± \(.u2_inst.err[2])", ve(.lambda_yy)] | @tsv' "$f"
  done
} > "$fin"
cat "$fin"
