#!/usr/bin/env bash
# The mu(I) law fitted to the committed rows (issue #12, item 2: a start predicted from the
# rheology): mu = tan(theta) against I (fitcorr's I_bulk, the I of docs/validation.md) of each
# row's fit, fitted to Jop, Forterre and Pouliquen's form mu(I) = mu_s + (mu_2 - mu_s) / (1 + I_0/I),
# i.e. I(mu) = I_0 (mu - mu_s) / (mu_2 - mu), by least squares in ln I (a grid over mu_s < tan of
# the smallest angle and mu_2 > tan of the largest, I_0 solved in closed form for each pair).
# With the flow's phi uniform, P = phi rho_g g cos(theta) (h - z) makes gamma-dot(z) =
# I sqrt(g cos(theta) (h - z)) / d, so the surface speed over the base is
#   V = (2/3) I(tan theta) sqrt(cos theta) h^(3/2)        (d = g = 1)
# which inputs/chute.in -var rheology 1 uses as the speed of its Bagnold start profile.
#   bench/rheology_fit.sh [THETA H]     prints mus mu2 I0 (and V for THETA, H)
#   EXCLUDE=25 bench/rheology_fit.sh 25 20   leaves the rows at that angle out (a prediction)
#   bench/rheology_fit.sh --check          fails unless inputs/chute.in's defaults are this fit (ctest)
# Rows: bench/validation/ROW.fit.json for ROWS (default: the committed rows on our base).
set -euo pipefail
val=$(cd "$(dirname "$0")/validation" && pwd)
rows=${ROWS:-"t21h20 t23h20 t25h20 t26h20 t23h40"}
if [ "${1:-}" = --check ]; then
  read -r _ mus _ mu2 _ i0 _ < <(bash "$0")
  for kv in "mus $mus" "mu2 $mu2" "I0 $i0"; do
    set -- $kv
    grep -q "^variable $1 index $2\$" "$val/../../inputs/chute.in" ||
      { echo "rheology_fit.sh: inputs/chute.in's $1 is not the fit's $2" >&2; exit 1; }
  done
  echo "inputs/chute.in holds the fit: mus $mus mu2 $mu2 I0 $i0"
  exit 0
fi
for row in $rows; do jq -r '[.theta, .I_bulk.value] | @tsv' "$val/$row.fit.json"; done |
  awk -v exclude="${EXCLUDE:-}" -v theta="${1:-}" -v h="${2:-}" '
  function tanp(a) { return sin(a * atan2(0, -1) / 180) / cos(a * atan2(0, -1) / 180) }
  exclude == "" || $1 != exclude { n++; mu[n] = tanp($1); lnI[n] = log($2) }
  END {
    if (n < 3) { print "rheology_fit.sh: fewer than 3 rows" > "/dev/stderr"; exit 1 }
    lo = 1e9; hi = -1e9
    for (i = 1; i <= n; i++) { if (mu[i] < lo) lo = mu[i]; if (mu[i] > hi) hi = mu[i] }
    best = 1e300
    for (a = 0; a < 800; a++) { ms = lo - 0.2 + 0.2 * (a + 0.5) / 800
      for (b = 0; b < 800; b++) { m2 = hi + 0.6 * (b + 0.5) / 800
        # ln I = ln I0 + ln g: ln I0 is the mean of ln I - ln g
        s = 0; for (i = 1; i <= n; i++) { g[i] = log((mu[i] - ms) / (m2 - mu[i])); s += lnI[i] - g[i] }
        l0 = s / n; r = 0; for (i = 1; i <= n; i++) r += (lnI[i] - g[i] - l0) ^ 2
        if (r < best) { best = r; bms = ms; bm2 = m2; bl0 = l0 } } }
    printf "mus %.4f mu2 %.4f I0 %.4f rms_lnI %.4f rows %d\n", bms, bm2, exp(bl0), sqrt(best / n), n
    if (theta != "") { t = tanp(theta); c = cos(theta * atan2(0, -1) / 180)
      if (t <= bms || t >= bm2) { print "rheology_fit.sh: theta outside the fitted law" > "/dev/stderr"; exit 1 }
      I = exp(bl0) * (t - bms) / (bm2 - t)
      printf "theta %s h %s I %.4f V %.3f\n", theta, h, I, 2.0 / 3.0 * I * sqrt(c) * h ^ 1.5 } }'
