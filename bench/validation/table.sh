#!/usr/bin/env bash
# The side-by-side table of docs/validation.md, made from bench/validation/results.json (so the
# two always agree): ours ± error | paper | pass/miss per quantity and row, against the issue's
# targets (phi_bulk +-0.005, <v_x> +-5 %, gdot and I +-10 %, lambda_yy +-5 %).
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
# main: the rows as we read the paper (9089 / 17889 flowing grains, z from the top of the base);
# base-counted: the rows ROWnb of base_count.sh (docs/validation.md, (f))
for reading in main base-counted; do
[ $reading = base-counted ] && printf '\nBase counted (9089 / 17889 include the base, z_layer 1 d lower):\n\n'
jq -r --arg reading "$reading" '
  def f($x; $n): if $x == null then "–" else ($x * pow(10; $n) | round / pow(10; $n) | tostring) end;
  def rel($a; $b): if $a == null or $b == null then null else (($a - $b) / $b) end;
  def mark($ok): if $ok == null then "" elif $ok then " ✓" else " ✗" end;
  def within($a; $b; $tol): if $a == null or $b == null then null else ((rel($a; $b) | fabs) <= $tol) end;
  [.[] | select(.paper | type == "object") | select(.paper.phi_bulk != null)
       | select((.reading != null) == ($reading == "base-counted"))] | sort_by([.h, .theta]) as $rows |
  "| quantity | " + ([$rows[] | "\(.theta)°, h \(.h): ours | paper"] | join(" | ")) + " |",
  "|---|" + ([$rows[] | "---|---"] | join("|")) + "|",
  "| equilibration steps | " + ([$rows[] | "\(.equil_steps // "not run") | 1–2·10⁷"] | join(" | ")) + " |",
  "| production steps | " + ([$rows[] | "\(.prod_steps // "–") | –"] | join(" | ")) + " |",
  "| φ_bulk | " + ([$rows[] | "\(f(.phi_bulk; 4))\(mark(if .phi_bulk == null then null else ((.phi_bulk - .paper.phi_bulk) | fabs) <= 0.005 end)) | \(.paper.phi_bulk)"] | join(" | ")) + " |",
  "| ⟨v_x⟩ | " + ([$rows[] | "\(f(.vx; 2)) ± \(f(.vx_err; 3))\(mark(within(.vx; .paper.vx; 0.05))) | \(.paper.vx)"] | join(" | ")) + " |",
  "| γ̇τ₀ | " + ([$rows[] | "\(f(.gammadot; 3)) ± \(f(.gammadot_err; 3))\(mark(within(.gammadot; .paper.gammadot; 0.10))) | \(.paper.gammadot)"] | join(" | ")) + " |",
  "| I | " + ([$rows[] | "\(f(.I; 3)) ± \(f(.I_err; 3))\(mark(within(.I; .paper.I; 0.10))) | \(.paper.I)"] | join(" | ")) + " |",
  "| ⟨(u_x^inst)²⟩ | " + ([$rows[] | "\(f(.u2[0]; 3)) | \(.paper.u2[0])"] | join(" | ")) + " |",
  "| ⟨(u_y^inst)²⟩ | " + ([$rows[] | "\(f(.u2[1]; 3)) | \(.paper.u2[1])"] | join(" | ")) + " |",
  "| ⟨(u_z^inst)²⟩ | " + ([$rows[] | "\(f(.u2[2]; 3)) | \(.paper.u2[2])"] | join(" | ")) + " |",
  "| λ_yy(ε = 0.1) | " + ([$rows[] | "\(f(.lambda_yy; 3)) ± \(f(.lambda_yy_err; 3))\(mark(within(.lambda_yy; .paper.lambda_yy; 0.05))) | \(.paper.lambda_yy)"] | join(" | ")) + " |"
' "$val/results.json"
done
echo
# Appendix B rows: lambda at dt = 1 tau0 from the first four points, 20 x 20 against 40 x 40
jq -r '
  def f($x; $n): if $x == null then "–" else ($x * pow(10; $n) | round / pow(10; $n) | tostring) end;
  def mark($a; $b): if $a == null or $b == null then "" elif ((($a - $b) / $b) | fabs) <= 0.05 then " ✓" else " ✗" end;
  [.[] | select(.paper | type == "object") | select(.paper.lambda_yy_dt1 != null)] as $rows |
  "| Appendix B (h = 10, 23°, Δt = 1 τ₀) | " + ([$rows[] | "\(.paper.base): ours | paper"] | join(" | ")) + " |",
  "|---|" + ([$rows[] | "---|---"] | join("|")) + "|",
  "| equilibration steps | " + ([$rows[] | "\(.equil_steps) | –"] | join(" | ")) + " |",
  "| λ_yy | " + ([$rows[] | "\(f(.lambda_yy_dt1.value; 3)) ± \(f(.lambda_yy_dt1.err; 3))\(mark(.lambda_yy_dt1.value; .paper.lambda_yy_dt1)) | \(.paper.lambda_yy_dt1)"] | join(" | ")) + " |",
  "| λ_xx | " + ([$rows[] | "\(f(.lambda_xx_dt1.value; 3)) ± \(f(.lambda_xx_dt1.err; 3))\(mark(.lambda_xx_dt1.value; .paper.lambda_xx_dt1)) | \(.paper.lambda_xx_dt1)"] | join(" | ")) + " |",
  "| φ_bulk, ⟨v_x⟩, γ̇τ₀ at z = 6 | " + ([$rows[] | "\(f(.phi_bulk; 3)), \(f(.vx; 2)), \(f(.gammadot; 3)) | –"] | join(" | ")) + " |"
' "$val/results.json"
