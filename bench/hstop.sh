#!/usr/bin/env bash
# Does a thin pile stop? The paper's h_stop(25 deg) is 5 d (its Fig. of h_stop; Silbert et al.
# 2001): a flow thinner than that comes to rest. Piles of height H (the `height` keyword) on a
# 20 d x 10 d base at THETA (default 25), started flowing (Bagnold profile, surface speed
# 9.2 (H/20)^1.5, the h = 20 start scaled by Bagnold's h^(3/2)), run STEPS steps (default 5e5 =
# 50 tau0), on two bases: the authors' (bench/authors_tile.sh) and fix chute/base's default.
# Prints <v_x> of the pile after 10, 25 and 50 tau0 and the final flow state (4 = stopped).
#   bench/hstop.sh run "2 3 4 5 6" [STEPS] | table
set -euo pipefail
source "$(dirname "$0")/lib.sh"
what=${1:?run or table}
heights=${2:-2 3 4 5 6}
steps=${3:-500000}
theta=${THETA:-25}
run_folder bench/hstop
case $what in
  run)
    private_copies
    for h in $heights; do
      zhi=$(awk -v h="$h" 'BEGIN { print 2.1 * h + 4 }')
      v=$(awk -v h="$h" 'BEGIN { printf "%.3f", 9.2 * (h / 20) ^ 1.5 }')
      "$here/bench/authors_tile.sh" "authors_h$h.base.data" "$zhi"
      for base in authors default; do
        from=(); [ $base = authors ] && from=(-var start "authors_h$h.base.data")
        "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx 20 -var ly 10 \
          -var h "$h" -var theta "$theta" -var seed 12345 -var bagnold "$v" -var run "$steps" \
          -var thermo 10000 "${from[@]}" -var out "${base}_h$h" -log "${base}_h$h.log" -screen none
      done
    done ;;
  table)
    tsv=$res/hstop_t${theta}.tsv
    printf 'base\th\tgrains\tvx_10tau\tvx_25tau\tvx_50tau\tflow_state\n' > "$tsv"
    for log in $(ls authors_h*.log default_h*.log | sort -V); do
      name=${log%.log} base=${name%_h*} h=${name#*_h}
      awk -v base="$base" -v h="$h" '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
        on && NF > 8 && $1 ~ /^[0-9]+$/ { n = $4; if ($1 == 100000) a = $5; if ($1 == 250000) b = $5; if ($1 == 500000) c = $5; st = $10 }
        END { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", base, h, n, a, b, c, st }' "$log" >> "$tsv"
    done
    cat "$tsv" ;;
esac
