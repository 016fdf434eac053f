#!/usr/bin/env bash
# Where (k_n, dt) runs stay stable: a small dense pile (8 d x 8 d, h = 6, theta = 25, settled for
# 10 tau0 at the paper's k_n = 2e5, dt = 1e-4), then 1 simulated tau0 per (k_n, dt) pair from that
# state; "stable" = the run ends without fix chute/base's stability guard (or LAMMPS) stopping it,
# with the largest overlap delta/d seen at 20 thermo steps (the paper's grains: ~1e-3).
# gamma_n scales as sqrt(k_n) from the paper's pairs (2e3: 5, 2e5: 50, 2e7: 500). Markdown table.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
scratch_folder
"$build/lmp" -in "$here/inputs/chute.in" -var plugin "$build/chuteplugin.so" -var lx 8 -var ly 8 \
  -var h 6 -var run 100000 -var bagnold 1 -var thermo 100000000 -var out pile -log pile.log -screen none > /dev/null 2>&1 ||
  { echo "settling the pile failed" >&2; exit 1; }
kns=(2e3 2e4 2e5 2e7)
dts=(1e-5 3e-5 1e-4 3e-4 1e-3 3e-3 1e-2)
printf "| k_n (mg/d) \\\\ dt (tau0) |"; for dt in "${dts[@]}"; do printf " %s |" "$dt"; done; echo
printf "|---|"; for dt in "${dts[@]}"; do printf -- "---|"; done; echo
for kn in "${kns[@]}"; do
  gn=$(awk -v k="$kn" 'BEGIN{printf "%.4g", 50*sqrt(k/2e5)}')
  printf "| %s (gamma_n %s) |" "$kn" "$gn"
  for dt in "${dts[@]}"; do
    steps=$(awk -v d="$dt" 'BEGIN{printf "%d", 1.0/d}')
    if [ "$steps" -gt 200000 ]; then printf " (skipped: %s steps) |" "$steps"; continue; fi
    "$build/lmp" -in "$here/bench/map.in" -var plugin "$build/chuteplugin.so" -var start pile.data \
      -var kn "$kn" -var gamman "$gn" -var dt "$dt" -log map.log -screen none > /dev/null 2>&1
    if grep -q "ERROR" map.log; then
      why=$(grep -o "integration is unstable\|Lost atoms" map.log | head -1)
      printf " unstable (%s) |" "${why:-error}"
    else
      # largest overlap delta/d over the thermo steps
      ov=$(awk '/^ *Step/{on=1; next} /^Loop/{on=0} on && NF==2 && $1>0 {if ($2>m) m=$2} END{printf "%.2g", m}' map.log)
      printf " stable, overlap %s |" "$ov"
    fi
  done
  echo
done
rm -rf "$work"
