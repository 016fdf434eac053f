#!/usr/bin/env bash
# How equilibrated is a row? From its equilibration logs ($CHUTECORR_RUNS/ROW/log.chunkK, or
# their copies bench/validation/logs/ROW.equil.chunkK.log): the means of <v_x> and of the kinetic
# energy per grain over windows of WINDOW steps (default 5e5; single thermo samples fluctuate by a few %), whatever the
# chunk size of the logs; the relative change of each over the last three windows (1.5e6 steps at
# the default); and, when the last three window means approach a limit monotonically by steps
# above 0.5 % (well above the scatter of window means), that limit by Aitken's extrapolation (a geometric approach v_inf + A r^k) with the relaxation time it
# implies. Chunks that did not finish (no "Loop time": killed with their session) are skipped;
# a log that starts from a data file (step 0 again) continues the steps of the one before it.
# The row counts as stationary when both changes are below 2 % (docs/validation.md, (e)).
#   bench/validation/equilibration.sh ROW        (WINDOW=1000000 ... for other windows)
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
row=${1:?ROW}
window=${WINDOW:-500000}
# the run folder's logs while it exists (they grow while a row equilibrates); else the committed
# copies that run.sh made
logs=$(ls "${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/$row"/log.chunk* 2>/dev/null | sort -V || true)
[ -n "$logs" ] || logs=$(ls "$val"/logs/"$row".equil.chunk*.log | sort -V)
for f in $logs; do
  # one line per thermo sample: step, <v_x>, KE per grain; the first sample of a run repeats the
  # last of the one before and is left out
  awk '/^ *Step/ { on = 1; first = 1; next } /^Loop/ { on = 0; done = 1 }
       on && NF > 8 && $1 ~ /^[0-9]+$/ { if (first) { first = 0; next } line[++n] = $1 " " $5 " " $7 }
       END { if (done) for (i = 1; i <= n; i++) print line[i] }' "$f"
  echo "end-of-log"
done | awk -v W="$window" '
  /^end-of-log/ { n_in_log = 0; next }
  {
    s = $1
    if (n_in_log == 0 && s + offset <= last) offset = last   # a data-file start: steps from 0 again
    n_in_log++
    t = s + offset; last = t
    k = int((t - 1) / W)
    v[k] += $2; e[k] += $3; c[k]++; if (k > kmax) kmax = k
  }
  END {
    m = 0
    for (k = 0; k <= kmax; k++) {
      if (!c[k] || (k == kmax && last < (k + 1) * W)) continue   # a window not yet full
      m++; vm[m] = v[k] / c[k]; km[m] = e[k] / c[k]
      printf "window ending at step %9d: mean <v_x> %8.4f, mean KE/grain %9.4f\n", (k + 1) * W, vm[m], km[m]
    }
    if (m >= 4) {
      dv = (vm[m] - vm[m-3]) / vm[m-3]; dk = (km[m] - km[m-3]) / km[m-3]
      printf "change over the last 3 windows: <v_x> %+.2f %%, KE %+.2f %% -> %s\n", 100 * dv, 100 * dk,
             (dv < 0.02 && dv > -0.02 && dk < 0.02 && dk > -0.02) ? "stationary" : "still drifting"
    }
    if (m >= 3) {
      a = vm[m-2]; b = vm[m-1]; c3 = vm[m]
      # only a trend well above the scatter of window means (~0.1-0.2 %) is extrapolated
      if ((b - a) * (c3 - b) > 0 && (c3 - b) * (c3 - b) < (b - a) * (b - a) && (b - a) * (b - a) > (0.005 * c3) ^ 2) {
        r = (c3 - b) / (b - a); vinf = c3 + (c3 - b) * r / (1 - r)
        printf "Aitken limit of <v_x> from the last 3 windows: %.4f (the last window is %+.2f %% from it; relaxation time %.3g steps)\n",
               vinf, 100 * (c3 - vinf) / vinf, -W / log(r)
      } else print "Aitken limit of <v_x>: none (the last 3 window means do not approach a limit monotonically by more than 0.5 %)"
    }
  }'
