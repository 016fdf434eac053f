#!/usr/bin/env bash
# bench/validation/refit.sh rewrites committed fits (ROW.fit.json) from the production run files:
# in a tree of its own, with a made-up fitcorr, a fit that fails part way (it prints half a JSON
# object and exits 2) leaves the committed fit as it was and no .part, and stops with the failure;
# one that ends well replaces it (and the surface layer's fit, for a row that measures it).
#   refit.sh REPO
set -euo pipefail
repo=$1
source "$(dirname "$0")/tree.sh"  # tmp, fail, bench_tree
bench_tree validation/refit.sh
val=$tree/bench/validation
# rows.txt's column 9 says whether the row measures the surface layer
printf '# row theta h lx ly n vx zlayer surface\nr1 25 20 20 20 9089 9.2 11.5 1\n' > "$val/rows.txt"
export CHUTECORR_RUNS=$tmp/runs
mkdir -p "$CHUTECORR_RUNS/production/r1"
touch "$CHUTECORR_RUNS/production/r1/prod.h5" "$CHUTECORR_RUNS/production/r1/prod.surface.h5"
echo '{"committed": true}' > "$val/r1.fit.json"
echo '{"committed surface": true}' > "$val/r1.surface.fit.json"
printf '#!/bin/sh\necho "{\\"half\\": "\nexit 2\n' > "$tree/build/fitcorr"
chmod +x "$tree/build/fitcorr"
if bash "$val/refit.sh" r1 > "$tmp/out" 2>&1; then fail "a failed fit ended with exit 0"; fi
[ "$(cat "$val/r1.fit.json")" = '{"committed": true}' ] || fail "the committed fit was cut: $(cat "$val/r1.fit.json")"
[ "$(cat "$val/r1.surface.fit.json")" = '{"committed surface": true}' ] || fail "the surface fit changed"
ls "$val" | grep -q '\.part$' && fail ".part left: $(ls "$val")"
printf '#!/bin/sh\necho "{\\"file\\": \\"${8##*/}\\"}"\n' > "$tree/build/fitcorr"
bash "$val/refit.sh" r1 > "$tmp/out" 2>&1 || fail "refit: $(cat "$tmp/out")"
[ "$(cat "$val/r1.fit.json")" = '{"file": "prod.h5"}' ] || fail "r1.fit.json: $(cat "$val/r1.fit.json")"
[ "$(cat "$val/r1.surface.fit.json")" = '{"file": "prod.surface.h5"}' ] || fail "surface: $(cat "$val/r1.surface.fit.json")"
echo "refit.sh: a failed fit replaces nothing, a whole one replaces the committed fit"
