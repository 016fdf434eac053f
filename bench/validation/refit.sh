#!/usr/bin/env bash
# Fit a row's production run file(s) again (after a change of fitcorr; production stays):
#   bench/validation/refit.sh ROW...
# reads $CHUTECORR_RUNS/production/ROW/prod.h5 (and prod.surface.h5 when the row measures the
# surface), writes OUT/ROW.fit.json and OUT/ROW.surface.fit.json (OUT default bench/validation/).
# run.sh ends with it, so every fit in the table is made by this one command.
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
val=$here/bench/validation
out=${OUT:-$val}
fit=("$build/fitcorr" fit --format json --bootstrap 200 --seed 1)
for row in "$@"; do
  dir=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/production/$row
  [ -f "$dir/prod.h5" ] || { echo "refit.sh: no $dir/prod.h5" >&2; exit 2; }
  # (a fit that fails leaves the committed one as it was: write_whole)
  write_whole "$out/$row.fit.json" "${fit[@]}" "$dir/prod.h5"
  surface=$(awk -v r="$row" '$1 == r { print $9 }' "$val/rows.txt")
  if [ "$surface" = 1 ]; then write_whole "$out/$row.surface.fit.json" "${fit[@]}" "$dir/prod.surface.h5"; fi
done
