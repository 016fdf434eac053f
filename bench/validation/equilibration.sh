#!/usr/bin/env bash
# How equilibrated is a row? From its equilibration logs (bench/validation/logs/ROW.equil.chunkK.log
# or $CHUTECORR_RUNS/ROW/log.chunkK): <v_x> and the kinetic energy per grain at the end of every
# finished chunk (means over the chunk's thermo samples: single samples fluctuate by a few %),
# and the relative change of each over the last three chunks (1.5e6 steps at the default chunk
# size). Chunks that did not finish (no "Loop time": killed with their session) are skipped. The row counts as stationary when both changes are below 2 % (docs/validation.md, (e)).
#   bench/validation/equilibration.sh ROW
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
row=${1:?ROW}
logs=$(ls "$val"/logs/"$row".equil.chunk*.log 2>/dev/null | sort -V || true)
[ -n "$logs" ] || logs=$(ls "${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/$row"/log.chunk* | sort -V)
for f in $logs; do
  awk '/^ *Step/ { on = 1; first = 1; next } /^Loop/ { on = 0; done = 1 }
       on && NF > 8 { if (first) { first = 0; next } s = $1; v += $5; k += $7; n++ }
       END { if (done && n) print s, v / n, k / n }' "$f"
done | awk '{ s[NR] = $1; v[NR] = $2; k[NR] = $3; printf "chunk ending at step %9d: mean <v_x> %8.4f, mean KE/grain %9.4f\n", $1, $2, $3 }
  END { if (NR >= 4) printf "change over the last 3 chunks: <v_x> %+.2f %%, KE %+.2f %% -> %s\n",
          100 * (v[NR] - v[NR-3]) / v[NR-3], 100 * (k[NR] - k[NR-3]) / k[NR-3],
          ((v[NR] - v[NR-3]) / v[NR-3] < 0.02 && (v[NR-3] - v[NR]) / v[NR-3] < 0.02 &&
           (k[NR] - k[NR-3]) / k[NR-3] < 0.02 && (k[NR-3] - k[NR]) / k[NR-3] < 0.02) ? "stationary" : "still drifting" }'
