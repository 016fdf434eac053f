#!/usr/bin/env bash
# h_stop(theta), the thickness below which a pile stops (issue #16, item 6; Table I's first row,
# from Silbert et al. 2003). Protocol: piles of thickness H (keyword height) on a LX x LY base
# (default 20 d x 10 d, one tile of the authors' base) at
# THETA, each started flowing (Bagnold profile, surface speed 9.2 (H/20)^1.5 as the h = 20 start
# scaled by Bagnold's h^(3/2)), are run until fix chute/base says either "stopped" (flow state 4:
# <v_x> below vstop) or "stationary" (verdict 1, its window 200 tau0 (H/20)^2, after at least
# MIN_TAU), or until LIMIT_TAU; each pile on two bases, the authors' (bfile bench/data.chute,
# tile 20 x 10) and fix chute/base's generated one. h_stop lies between the thickest pile that
# stopped and the thinnest that flows steadily; a pile still decelerating at the limit is
# undecided (the time to stop, not the base, may be what differs).
#   bench/hstop_driver.sh THETA "H1 H2 ..." [LIMIT_TAU] [MIN_TAU]   (defaults 200 and 20 tau0)
# WINDOW_TAU=W gives the verdict a fixed window of W tau0 (fix chute/base keyword stationary)
# instead of 200 tau0 (H/20)^2, which near h_stop is far shorter than the time to stop.
# CONTINUE=1 runs each pile LIMIT_TAU more from its own end state (NAME.data of the earlier run
# in the run folder; contact histories start anew), into tTHETA_continued.tsv, whose tau column
# counts the earlier run's time too; CONTINUE=undecided continues only the piles whose outcome
# was undecided (the registered reading of 23 and 21 degrees). BASES="authors generated"
# (default) chooses the bases.
# GAMMAT=G runs the piles with tangential damping G (inputs/chute.in -var gammat; Silbert et al.
# 2003 used gamman/2 = 25), into tTHETA_gammatG.tsv, the piles named *_gtG. LX, LY other than the
# one tile 20 x 10 go into tTHETA_tileLXxLY.tsv, the piles named *_tileLXxLY.
# Results: $CHUTECORR_RUNS/bench/hstop_driver/t$THETA.tsv (one row per pile, appended as it ends)
# and t${THETA}_series.tsv (each pile's <v_x> every 10 tau0).
# Resumable: a finished pile (its row in the table) is not run again, and a pile stopped part way
# goes on from its newest restart file (every RESTART_EVERY steps, default 2e5 = 20 tau0; the
# stationarity window comes with it, the 5 tau0 flow-state window starts anew), its log
# NAME.resumeK.log beside NAME.log.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
theta=${1:?usage: hstop_driver.sh THETA "H1 H2 ..." [LIMIT_TAU] [MIN_TAU]}
heights=${2:?heights}
limit_tau=${3:-200} min_tau=${4:-20}
# (bench/resume.sh) each becomes a file name or a number of steps (tau / 1e-4 <= 2^31 - 1)
decimal_number theta THETA 0 90
for h in $heights; do decimal_number h H 0 1000; done
[ -n "${heights// /}" ] || { echo "hstop_driver.sh: no heights given" >&2; exit 2; }
decimal_number limit_tau LIMIT_TAU 0 214748
decimal_number min_tau MIN_TAU 0 214748
awk -v a="$min_tau" -v b="$limit_tau" 'BEGIN { exit !(a + 0 <= b + 0) }' ||
  { echo "hstop_driver.sh: MIN_TAU $min_tau must not exceed LIMIT_TAU $limit_tau" >&2; exit 2; }
lx=${LX:-20} ly=${LY:-10}  # the authors' tile is 20 d x 10 d
run_folder bench/hstop_driver shared
tag="" suffix="" contact=()
if [ -n "${GAMMAT:-}" ]; then tag=_gammat$GAMMAT suffix=_gt$GAMMAT contact=(-var gammat "$GAMMAT"); fi
# another base than one 20 d x 10 d tile: its own results and pile names
if [ "$lx" != 20 ] || [ "$ly" != 10 ]; then tag+=_tile${lx}x$ly suffix+=_tile${lx}x$ly; fi
# one driver per angle and base, before its private copies are replaced; each has its own (the
# drivers of other angles share the folder, and their LAMMPS runs read theirs meanwhile)
one_run_at_a_time "$runs/t$theta$tag.lock" "the $theta-degree piles$tag are already being run"
own=t$theta$tag.private
# a pile resumed from its restart file runs on the copies it started with (COPIES: bench/resume.sh)
own_copies "${COPIES:-ask}" "$own" "$here/inputs/chute.in" "$build/chuteplugin.so" \
  "$build/data.chute"
first_tsv=t$theta$tag.tsv
tsv=$first_tsv
continue=${CONTINUE:-0}
case $continue in
  0 | 1 | undecided) ;;
  *) echo "hstop_driver.sh: CONTINUE must be 0, 1 or undecided, got $continue" >&2; exit 2 ;;
esac
[ "$continue" != 0 ] && tsv=t$theta${tag}_continued.tsv
[ -f "$tsv" ] || printf 'base\th\tgrains\tsteps\ttau\tvx_end\tflow_state\tverdict\toutcome\n' > "$tsv"
steps=$(awk -v t="$limit_tau" 'BEGIN { printf "%d", t / 1e-4 }')
window=()
if [ -n "${WINDOW_TAU:-}" ]; then
  window=(-var base "stationary $(awk -v t="$WINDOW_TAU" 'BEGIN { printf "%d", t / 1e-4 }') 0.01")
fi
restart_every=${RESTART_EVERY:-200000}
step_count restart_every RESTART_EVERY 0  # (bench/resume.sh)
min_steps=$(awk -v t="$min_tau" 'BEGIN { printf "%d", t / 1e-4 }')
cat > "$own/halt.inc" <<HALT
# stop the run once the pile has stopped, or flows steadily (after the minimum time)
variable hstop_done equal "(f_scene[8] == 4) || (f_scene[13] == 1 && step > ${min_steps})"
fix hstop_halt all halt 10000 v_hstop_done > 0.5 error continue
HALT
for h in $heights; do
  v=$(awk -v h="$h" 'BEGIN { printf "%.3f", 9.2 * (h / 20) ^ 1.5 }')
  for base in ${BASES:-authors generated}; do
    name=${base}_h$h$suffix
    grep -q "^$base	$h	" "$tsv" && continue  # done before (resumable)
    file=(); [ $base = authors ] && file=(-var bfile "$own/data.chute" -var btilex 20 -var btiley 10)
    from=(-var seed 12345 -var bagnold "$v") log=$name.log out=$name earlier=0
    if [ "$continue" != 0 ]; then
      # the earlier run's end state: its base grains come with it (btype 2)
      read -r earlier outcome < <(awk -v b="$base" -v h="$h" '$1 == b && $2 == h { print $4, $9 }' \
        "$first_tsv") || true  # steps and outcome of the first run (none: empty)
      [ "$continue" = undecided ] && [ "${outcome:-}" != undecided ] && continue
      [ -n "$earlier" ] && [ -f "$name.data" ] || { echo "no earlier run of $name" >&2; continue; }
      cp "$name.data" "${name}_start.data"
      from=(-var start "${name}_start.data") file=() log=${name}_c.log out=${name}_c
    fi
    # a pile stopped part way: on from the newer of its whole restart files (the logs read in
    # order)
    logs=("$log")
    newest=$(newest_restart "$out.restart.a" "$out.restart.b")
    if [ -n "$newest" ]; then
      k=0
      while [ -f "$out.resume$k.log" ]; do logs+=("$out.resume$k.log"); k=$((k + 1)); done
      log=$out.resume$k.log
      logs+=("$log")
      cp "$newest" "$out.resume.restart"
      from=(-var restart "$out.resume.restart") file=()
      echo "$name: on from its restart file ($newest)" >&2
    fi
    "$build/lmp" -in "$own/chute.in" -var plugin "$runs/$own/chuteplugin.so" -var lx "$lx" \
      -var ly "$ly" -var h "$h" -var theta "$theta" "${from[@]}" "${contact[@]}" -var run "$steps" -var upto 1 \
      -var thermo 10000 -var extra "$own/halt.inc" "${file[@]}" "${window[@]}" -var out "$out" -log "$log" \
      -var restartevery "$restart_every" -screen none
    rm -f "$out.resume.restart" "$out.restart.a" "$out.restart.b" "$out.restart"
    # the outcome from the last row of the last log
    awk -v base="$base" -v h="$h" -v earlier="$earlier" '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
      on && NF > 14 && $1 ~ /^[0-9]+$/ { step = $1; n = $4; vx = $5; st = $10; ver = $16 }
      END { out = st == 4 ? "stopped" : (ver == 1 ? "flows" : "undecided")
            printf "%s\t%s\t%s\t%s\t%.0f\t%s\t%s\t%s\t%s\n", base, h, n, step, (step + earlier) * 1e-4, vx, st, ver, out }' \
      "${logs[@]}" >> "$tsv"
    # the pile's <v_x> every 10 tau0 (tau counted from the first start), for the figure
    series=${tsv%.tsv}_series.tsv
    [ -f "$series" ] || printf 'pile\ttau\tvx\n' > "$series"
    # (a step that a resumed log repeats counts once, from the later log; none after the last's end)
    awk -v pile="$name" -v earlier="$earlier" '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
      on && NF > 14 && $1 ~ /^[0-9]+$/ { last = $1 }
      on && NF > 14 && $1 ~ /^[0-9]+$/ && $1 % 100000 == 0 { if (!($1 in vx)) order[n++] = $1; vx[$1] = $5 }
      END { for (i = 0; i < n; i++) if (order[i] <= last)
              printf "%s\t%.0f\t%s\n", pile, (order[i] + earlier) * 1e-4, vx[order[i]] }' \
      "${logs[@]}" >> "$series"
  done
done
cat "$tsv"
