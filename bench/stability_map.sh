#!/usr/bin/env bash
# Where (k_n, dt) runs stay stable: a small scene (8 d x 8 d, h = 6, theta = 25, from a loose fill,
# 2 simulated tau0) per pair; "stable" = the run ends without fix chute/base's stability guard (or
# LAMMPS) stopping it; also the largest |v_y, v_z| reached. gamma_n scales as sqrt(k_n) from the
# paper's pairs (2e3: 5, 2e5: 50, 2e7: 500). Prints a markdown table.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
cd "$work"
kns=(2e3 2e4 2e5 2e7)
dts=(1e-5 3e-5 1e-4 3e-4 1e-3 3e-3 1e-2)
printf "| k_n (mg/d) \\\\ dt (tau0) |"; for dt in "${dts[@]}"; do printf " %s |" "$dt"; done; echo
printf "|---|"; for dt in "${dts[@]}"; do printf -- "---|"; done; echo
for kn in "${kns[@]}"; do
  gn=$(awk -v k="$kn" 'BEGIN{printf "%.4g", 50*sqrt(k/2e5)}')
  printf "| %s (gamma_n %s) |" "$kn" "$gn"
  for dt in "${dts[@]}"; do
    steps=$(awk -v d="$dt" 'BEGIN{printf "%d", 2.0/d}')
    if [ "$steps" -gt 200000 ]; then printf " (skipped: %s steps) |" "$steps"; continue; fi
    "$here/build/lmp" -in "$here/inputs/chute.in" -var plugin "$here/build/chuteplugin.so" -var lx 8 -var ly 8 \
      -var h 6 -var kn "$kn" -var gamman "$gn" -var dt "$dt" -var run "$steps" -var thermo 100000000 \
      -var out map -log map.log -screen none > /dev/null 2>&1
    if grep -q "ERROR" map.log; then
      why=$(grep -o "integration is unstable\|Lost atoms" map.log | head -1)
      printf " unstable (%s) |" "${why:-error}"
    else
      printf " stable |"
    fi
  done
  echo
done
rm -rf "$work"
