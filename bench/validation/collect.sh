#!/usr/bin/env bash
# Gathers the rows that bench/validation/run.sh produced (ROW.fit.json, ROW.run.json) into
# bench/validation/results.json, next to the paper's values (paper.json). Needs jq.
#   bench/validation/collect.sh [OUT]   (default results.json; ctest regenerates into a temporary
#   file and compares it with the committed one)
#   results.json: a list, one object per row, keys theta h z_layer phi_bulk vx gammadot I u2
#   lambda_yy lambda_yy_err equil_steps prod_steps seed convention paper (+ errors, and for the
#   Appendix B rows lambda_yy_dt1 / lambda_xx_dt1; surface rows lambda_yy_vs_dt). Rows ROWnb
#   (bench/validation/base_count.sh) are the same rows read with the base counted; they carry
#   `reading` and the paper's values of ROW.
# I is gdot d / sqrt(P / (phi_bulk rho_g)), the convention that reproduces the paper's column
# (docs/validation.md); I_rho_g uses P / rho_g. u2 is <(u^inst)^2> from the grains' velocities.
set -euo pipefail
out=$(realpath -m "${1:-$(dirname "$0")/results.json}")
val=$(cd "$(dirname "$0")" && pwd)
cd "$val"
rows=()
for run in *.run.json; do
  name=${run%.run.json}
  fit=$name.fit.json
  [ -f "$fit" ] || continue
  rows+=("$(jq -n --arg name "$name" --slurpfile f "$fit" --slurpfile r "$run" --slurpfile p paper.json '
    ($f[0]) as $f | ($r[0]) as $r | ($name | endswith("nb")) as $nb |
    ($p[0].rows[$name] // $p[0].rows[$name | rtrimstr("nb")] // {}) as $paper |
    def lam($c; $t): [$f.lags[] | select((.lag_tau - $t) | fabs < 1e-9) | .components[] | select(.name == $c) | .lambda] | first;
    {name: $name, theta: $f.theta, h: $f.h, z_layer: $f.z_layer,
     phi_bulk: $f.phi_bulk.value, phi_bulk_err: $f.phi_bulk.err,
     vx: $f.vx.value, vx_err: $f.vx.err, gammadot: $f.gammadot.value, gammadot_err: $f.gammadot.err,
     I: $f.I_bulk.value, I_err: $f.I_bulk.err, I_rho_g: $f.I.value,
     u2: ($f.u2_inst.value // $f.u2.value), u2_err: ($f.u2_inst.err // $f.u2.err),
     u2_source: (if $f.u2_inst.value then "grain velocities" else "displacements at the smallest lag" end),
     lambda_yy: $f.lambda_yy.value, lambda_yy_err: $f.lambda_yy.err,
     lambda_yy_dt1: lam("yy"; 1), lambda_xx_dt1: lam("xx"; 1),
     equil_steps: $r.equil_steps, prod_steps: $r.prod_steps, seed: $r.seed,
     convention: "x2/d (gran/hertz/history 4e5 NULL 100 0 0.5 0)", paper: $paper}
    + (if $nb then {reading: "base counted: the paper'"'"'s grain count includes the base (404 fewer flowing grains), z_layer one diameter below the paper'"'"'s (docs/validation.md, (f))",
                    equil_steps_base_count: $r.equil_steps_base_count} else {} end)')")
  if [ -f "$name.surface.fit.json" ]; then
    rows+=("$(jq -n --arg name "$name.surface" --slurpfile f "$name.surface.fit.json" --slurpfile r "$run" '
      ($f[0]) as $f | ($r[0]) as $r |
      {name: $name, layer: "surface 400", theta: $f.theta, h: $f.h, z_layer: $f.z_layer,
       gammadot: $f.gammadot.value,
       lambda_yy_vs_dt: [$f.lags[] | {dt: .lag_tau, strain: .strain,
         lambda_yy: ([.components[] | select(.name == "yy") | .lambda.value] | first),
         lambda_yy_err: ([.components[] | select(.name == "yy") | .lambda.err] | first)}],
       equil_steps: $r.equil_steps, prod_steps: $r.prod_steps, seed: $r.seed,
       paper: "Fig. lyy_surf: rises with dt, levels off once the strain exceeds ~1; larger for smaller theta"}')")
  fi
done
# rows of paper.json without a run yet: listed with their status, so the file covers every row
for name in $(jq -r '.rows | keys[]' paper.json); do
  [ -f "$name.run.json" ] && continue
  rows+=("$(jq -n --arg name "$name" --slurpfile p paper.json '($p[0].rows[$name]) as $paper |
    {name: $name, theta: $paper.theta, h: $paper.h, z_layer: $paper.z_layer,
     status: "not run: equilibration not finished (docs/validation.md)", paper: $paper}')")
done
printf '%s\n' "${rows[@]}" | jq -s . > "$out"
[ -n "${1:-}" ] || jq -r '.[] | select(.paper | type == "object") | [.name, .phi_bulk, .paper.phi_bulk, .vx, .paper.vx, .lambda_yy, .paper.lambda_yy] | @tsv' "$out"
