#!/usr/bin/env bash
# Steps/s of the h = 20 scene (inputs/states/t25h20.data.gz) on 1 and 2 ranks: fix chute/base
# against stock fix gravity + fix freeze, and the cost of the in-situ measurement against the
# paper's way (dumping the layer slab every 100 steps). Prints a markdown table.
# Usage: bench/scene_speed.sh [steps] [repeats]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
steps=${1:-20000}
reps=${2:-3}
state=$here/inputs/states/t25h20.data.gz
scratch_folder
modify_share() {  # fraction of the loop time spent in fixes and the computes they invoke (Modify)
  awk '/^Loop time/{t=$4} /^Modify +\|/{m=$5} END{print m/t}' log.bench
}
rate() {  # np input extra-args... -> steps/s (best of the repeats: least disturbed by the machine)
  local np=$1 in=$2; shift 2
  local best=0
  for r in $(seq "$reps"); do
    mpirun --oversubscribe -np "$np" "$build/lmp" -in "$in" -var start "$state" -var run "$steps" -var warm "${WARM:-20000}" \
      -var plugin "$build/chuteplugin.so" "$@" -log log.bench -screen none
    local s
    s=$(awk -v n="$steps" -v t="$(awk '/^Loop time/{print $4}' log.bench | tail -1)" 'BEGIN{print n/t}')
    best=$(awk -v a="$best" -v b="$s" 'BEGIN{print (b>a)?b:a}')
    modify_share > share.last
  done
  echo "$best"
}
echo "Modify share of the loop time (fixes and the computes they call), from the same runs:" > shares.txt
echo "| ranks | stock gravity+freeze (steps/s) | chute/base (steps/s) | chute/base ÷ stock | + in-situ (1 layer, 6 comps, 5 lags, every 100) | overhead | paper's way (dump slab every 100) | overhead |"
echo "|---|---|---|---|---|---|---|---|"
for np in 1 2; do
  stock=$(rate "$np" "$here/bench/stock.in")
  base=$(rate "$np" "$here/bench/measure.in" -var mode none); mb=$(cat share.last)
  insitu=$(rate "$np" "$here/bench/measure.in" -var mode insitu); mi=$(cat share.last)
  dump=$(rate "$np" "$here/bench/measure.in" -var mode dump); md=$(cat share.last)
  echo "  $np ranks: Modify share: chute/base only $mb, with in-situ measurement $mi, with the slab dump $md" >> shares.txt
  awk -v np="$np" -v s="$stock" -v b="$base" -v i="$insitu" -v d="$dump" 'BEGIN{
    printf "| %d | %.0f | %.0f | %.3f | %.0f | %.3f | %.0f | %.3f |\n", np, s, b, b/s, i, b/i, d, b/d}'
done
cat shares.txt
ls -la "$work"/bench_dump.txt 2>/dev/null | awk '{print "dump file after one run: " $5/1e6 " MB"}'
rm -rf "$work"
