#!/usr/bin/env bash
# h_stop from the other side (issue #16, item 6): a pile of fixed thickness H, started flowing at
# the steepest angle of the list (Bagnold profile, surface speed 9.2 (H/20)^1.5, as
# bench/hstop_driver.sh), then continued from its end state at each lower angle for STEP_TAU,
# until it stops (fix chute/base flow state 4: <v_x> below vstop at the end of a stage). Its
# theta_stop(H) lies between the last angle at which it still flowed and the angle at which it
# stopped. bench/hstop_driver.sh starts every pile afresh at its angle; this comes down to it
# from a flowing state at a steeper one, a protocol Silbert et al. 2003 may have used (the paper
# does not say how its h_stop row was found). Each base as in hstop_driver.sh: the authors'
# (bfile bench/data.chute, tile 20 x 10) and fix chute/base's generated one.
#   bench/hstop_lower_theta.sh H "THETA1 THETA2 ..." [STEP_TAU]   (steepest first; default 100 tau0)
# BASES="authors generated" (default) chooses the bases; LX, LY another base size (default 20, 10).
# Results: $CHUTECORR_RUNS/bench/hstop_lower_theta/hH.tsv, one row per stage, appended as it ends
# (tau counts from the start; outcome stopped or flows); a rerun goes on after the last stage
# written (the stage that was running starts again from the previous one's end state).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
h=${1:?usage: hstop_lower_theta.sh H "THETA1 THETA2 ..." [STEP_TAU]}
thetas=${2:?angles, steepest first}
step_tau=${3:-100}
lx=${LX:-20} ly=${LY:-10}
run_folder bench/hstop_lower_theta
private_copies
cp "$build/data.chute" data.chute
tsv=h$h.tsv
[ -f "$tsv" ] || printf 'base\th\ttheta\ttau\tvx_end\tflow_state\tverdict\toutcome\n' > "$tsv"
steps=$(awk -v t="$step_tau" 'BEGIN { printf "%d", t / 1e-4 }')
speed=$(awk -v h="$h" 'BEGIN { printf "%.3f", 9.2 * (h / 20) ^ 1.5 }')
for base in ${BASES:-authors generated}; do
  previous="" stage=0
  for theta in $thetas; do
    stage=$((stage + 1))
    name=${base}_h${h}_t$theta
    row=$(awk -v b="$base" -v h="$h" -v t="$theta" '$1 == b && $2 == h && $3 == t' "$tsv")
    if [ -n "$row" ]; then  # done before (resumable)
      previous=$name
      [[ $row == *stopped ]] && break
      continue
    fi
    if [ -z "$previous" ]; then
      from=(-var seed 12345 -var bagnold "$speed")
      [ "$base" = authors ] && from+=(-var bfile data.chute -var btilex 20 -var btiley 10)
    else
      # the previous stage's end state, its base grains with it (contact histories start anew)
      cp "$previous.data" "${name}_start.data"
      from=(-var start "${name}_start.data")
    fi
    "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx "$lx" -var ly "$ly" \
      -var h "$h" -var theta "$theta" "${from[@]}" -var run "$steps" -var thermo 10000 \
      -var out "$name" -log "$name.log" -screen none
    tau=$(awk -v s="$stage" -v t="$step_tau" 'BEGIN { print s * t }')
    awk -v base="$base" -v h="$h" -v theta="$theta" -v tau="$tau" \
      '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
      on && NF > 14 && $1 ~ /^[0-9]+$/ { vx = $5; st = $10; ver = $16 }
      END { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", base, h, theta, tau, vx, st, ver,
            st == 4 ? "stopped" : "flows" }' "$name.log" >> "$tsv"
    previous=$name
    [[ $(tail -1 "$tsv") == *stopped ]] && break
  done
done
cat "$tsv"
