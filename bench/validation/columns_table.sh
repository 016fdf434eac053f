#!/usr/bin/env bash
# The results of the pre-registered columns (docs/validation.md, "Results under the
# pre-registration"), made from what archive_column.sh keeps of each finished column:
# logs/columns/NAME/replicas.json (fitcorr table --replicas of its last three replicas) and
# verdict.json (stationarity.py), against paper.json. The verdicts follow the registration's
# item 9: ✓ when the replica mean is within the target, ✗ otherwise, ✗ (≈) when the miss is
# within two replica standard errors of the target's edge. A CI test checks that the doc holds
# this output as it is.
#   bench/validation/columns_table.sh
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
for dir in "$val"/logs/columns/*/; do
  name=$(basename "$dir")
  [ -f "$dir/replicas.json" ] || continue
  row=t${name#a}
  jq -rn --arg name "$name" --arg row "$row" --slurpfile r "$dir/replicas.json" \
    --slurpfile v "$dir/verdict.json" --slurpfile p "$val/paper.json" '
    $r[0].quantities as $q | $p[0].rows[$row] as $t | $v[0] as $v |
    def f($x; $n): ($x * pow(10; $n) | round / pow(10; $n) | tostring);
    def pct($x): f($x * 100; 2) + " %";
    # ✓ / ✗ / ✗ (≈): |mean - paper| within tol (absolute: abs true), else within tol + 2 se
    def mark($m; $se; $paper; $tol; $abs):
      (if $abs then $tol else $tol * $paper end) as $lim | (($m - $paper) | fabs) as $d |
      if $d <= $lim then "✓" elif $d <= $lim + 2 * $se then "✗ (≈)" else "✗" end;
    def line($what; $key; $paper; $tol; $abs; $n):
      $q[$key] as $x |
      "| \($what) | \(f($x.mean; $n)) ± \(f($x.se_replicas; $n)) (\(f($x.se_bootstrap; $n))) | \($paper) | " +
      (if $abs then "± \($tol)" else "± \($tol * 100 | round) %" end) +
      " | \(((($x.mean - $paper) / $paper) * 100 * 10 | round / 10)) % | \(mark($x.mean; $x.se_replicas; $paper; $tol; $abs)) |";
    "**\($t.theta)°, h \($t.h)** (`\($name)`): stationary after \($v.last_step) steps; drifts over the last \($v.window_steps) steps: h \(pct($v.h.drift)) ± \(pct($v.h.drift_se)), ⟨v_x⟩ \(pct($v.vx.drift)) ± \(pct($v.vx.drift_se)), KE \(pct($v.ke.drift)) ± \(pct($v.ke.drift_se)).",
    "",
    "| quantity | mean of 3 replicas ± s/√3 (bootstrap bar) | Table I | target | difference | |",
    "|---|---|---|---|---|---|",
    line("φ_bulk"; "phi_bulk"; $t.phi_bulk; 0.005; true; 4),
    line("⟨v_x⟩"; "vx"; $t.vx; 0.05; false; 3),
    line("γ̇τ₀"; "gammadot"; $t.gammadot; 0.10; false; 4),
    line("I (I_bulk)"; "I_bulk"; $t.I; 0.10; false; 4),
    line("⟨(u_x^inst)²⟩"; "u2ix"; $t.u2[0]; 0.10; false; 4),
    line("⟨(u_y^inst)²⟩"; "u2iy"; $t.u2[1]; 0.10; false; 4),
    line("⟨(u_z^inst)²⟩"; "u2iz"; $t.u2[2]; 0.10; false; 4),
    line("λ_yy(ε = 0.1)"; "lambda_yy"; $t.lambda_yy; 0.05; false; 3),
    ""'
done
