#!/usr/bin/env bash
# Gathers the rows that bench/validation/run.sh produced (ROW.fit.json, ROW.run.json) into
# bench/validation/results.json, next to the paper's values (paper.json). Needs jq.
#   bench/validation/collect.sh [OUT]   (default results.json; ctest regenerates into a temporary
#   file and compares it with the committed one)
#   results.json: a list, one object per row, keys theta h z_layer phi_bulk vx gammadot I u2
#   lambda_yy lambda_yy_err equil_steps prod_steps seed convention paper (+ errors, and for the
#   Appendix B rows lambda_yy_dt1 / lambda_xx_dt1; surface rows lambda_yy_vs_dt). Rows ROWnb
#   (bench/validation/base_count.sh) are the same rows read with the base counted; they carry
#   `reading` and the paper's values of ROW. Rows aNAME are the pre-registered columns (below).
# I is gdot d / sqrt(P / (phi_bulk rho_g)), the convention that reproduces the paper's column
# (docs/validation.md); I_rho_g uses P / rho_g. u2 is <(u^inst)^2> from the grains' velocities.
set -euo pipefail
source "$(dirname "$0")/../lib.sh"  # write_whole
out=$(realpath -m "${1:-$(dirname "$0")/results.json}")
val=$(cd "$(dirname "$0")" && pwd)
# the files beside results.json are what it is made of (paper.json, the rows' fits, the columns'
# logs): an OUT among them would replace one of its own inputs
case $out in
  "$val/results.json") ;;
  "$val"/*) echo "collect.sh: OUT $1 is one of the files results.json is made of; give results.json or a file elsewhere" >&2
    exit 2 ;;
esac
[ ! -d "$out" ] || { echo "collect.sh: OUT $1 is a folder" >&2; exit 2; }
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
# the pre-registered columns (docs/validation.md, "Pre-registration"; bench/validation/column.sh),
# from what archive_column.sh keeps of each: a finished one (replicas.json: fitcorr table
# --replicas of its last three replicas) gets its numbers, replica and bootstrap bars, the drift
# across its replicas, the verdict's pile drifts, and a mark per target (registration item 9: "✓"
# when the replica mean is within the target, "✗ (≈)" when the miss is within two replica standard
# errors of the target's edge, else "✗"); an unfinished one its steps so far and last verdict.
# A column that column.sh ended at its last chunk (MAXCHUNKS, 12) without a stationary verdict is
# a miss (registration item 7: a column that is not stationary is not measured): its last three
# replicas are kept for information, without marks.
# This file owns the target rule: columns_table.sh renders these rows.
for dir in logs/columns/*/; do
  name=$(basename "$dir")
  # the columns are aNAME; another run kept here the same way (issue #12's protocol row p23h40,
  # on column.sh and archive_column.sh) is no Table I column
  case $name in a*) ;; *) continue ;; esac
  if [ -f "$dir/replicas.json" ]; then
    rows+=("$(jq -n --arg name "$name" --slurpfile r "$dir/replicas.json" --slurpfile v "$dir/verdict.json" \
      --slurpfile p paper.json '
      $r[0] as $r | $r.quantities as $q | $v[0] as $v | $p[0].rows["t" + ($name | ltrimstr("a"))] as $paper |
      ($v.verdict == "stationary") as $stationary |
      def q($key): $q[$key] | {value: .mean, err_replicas: .se_replicas, err_bootstrap: .se_bootstrap,
        replicas: .values, drift_across_replicas: .drift};
      # target: tol relative to the paper value, or absolute (abs true)
      def mark($x; $ref; $tol; $abs):
        (if $abs then $tol else $tol * $ref end) as $lim | (($x.value - $ref) | fabs) as $d |
        $x + {paper: $ref, target: (if $abs then {abs: $tol} else {rel: $tol} end),
              mark: (if ($stationary | not) then "–"
                     elif $d <= $lim then "✓" elif $d <= $lim + 2 * $x.err_replicas then "✗ (≈)" else "✗" end)};
      {name: $name, reading: "pre-registered (docs/validation.md, Pre-registration)",
       status: (if $stationary then "finished"
                else "finished, not stationary: a miss (its replicas for information, no marks)" end),
       theta: $q.theta.mean, h: $q.h.mean, z_layer: $q.z_layer.mean, replicas: $r.replicas,
       error_bar: "err_replicas (s/sqrt(n) across the replicas) decides the mark; err_bootstrap: the moving-block bootstrap bar of the mean",
       steps: $v.last_step,
       stationarity: {verdict: $v.verdict, window_steps: $v.window_steps,
         drift: ($v | {h, vx, ke} | map_values({value: .drift, err: .drift_se}))},
       phi_bulk: mark(q("phi_bulk"); $paper.phi_bulk; 0.005; true),
       vx: mark(q("vx"); $paper.vx; 0.05; false),
       gammadot: mark(q("gammadot"); $paper.gammadot; 0.10; false),
       I: mark(q("I_bulk"); $paper.I; 0.10; false),
       u2x: mark(q("u2ix"); $paper.u2[0]; 0.10; false),
       u2y: mark(q("u2iy"); $paper.u2[1]; 0.10; false),
       u2z: mark(q("u2iz"); $paper.u2[2]; 0.10; false),
       lambda_yy: mark(q("lambda_yy"); $paper.lambda_yy; 0.05; false),
       paper: $paper}')")
  elif [ -f "$dir/progress.log" ]; then
    steps=$(sed -n 's/.* chunk [0-9]* done (\([0-9]*\) steps).*/\1/p' "$dir/progress.log" | tail -1)
    verdict=$(sed -n 's/.* chunk [0-9]* done ([0-9]* steps): //p' "$dir/progress.log" | tail -1)
    rows+=("$(jq -n --arg name "$name" --argjson steps "${steps:-0}" --arg verdict "${verdict:-none yet}" --slurpfile p paper.json '
      $p[0].rows["t" + ($name | ltrimstr("a"))] as $paper |
      {name: $name, reading: "pre-registered (docs/validation.md, Pre-registration)",
       status: "running: not stationary yet", theta: $paper.theta, h: $paper.h, z_layer: $paper.z_layer,
       steps: $steps, last_verdict: $verdict, paper: $paper}')")
  fi
done
# Table I's ten columns (h 20 and 40) that no column run has started yet
for row in $(jq -r '.rows | to_entries[] | select(.value.h == 20 or .value.h == 40) | .key' paper.json); do
  name=a${row#t}
  [ -d "logs/columns/$name" ] && continue
  rows+=("$(jq -n --arg name "$name" --slurpfile p paper.json --arg row "$row" '$p[0].rows[$row] as $paper |
    {name: $name, reading: "pre-registered (docs/validation.md, Pre-registration)", status: "not started",
     theta: $paper.theta, h: $paper.h, z_layer: $paper.z_layer, paper: $paper}')")
done
# written whole or not at all (write_whole, bench/lib.sh: a full disk while jq wrote cut the
# previous results.json short)
rows_as_json() { printf '%s\n' "${rows[@]}" | jq -s .; }
write_whole "$out" rows_as_json
[ -n "${1:-}" ] || jq -r '.[] | select(.paper | type == "object") | select(.vx != null) |
  [.name, (.phi_bulk | .value? // .), .paper.phi_bulk, (.vx | .value? // .), .paper.vx,
   (.lambda_yy | .value? // .), .paper.lambda_yy] | @tsv' "$out"
