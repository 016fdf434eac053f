#!/usr/bin/env bash
# The results of the pre-registered columns (docs/validation.md, "Results under the
# pre-registration"): the finished columns of results.json (collect.sh makes them from what
# archive_column.sh keeps of each column, and owns the marks: registration item 9), rendered as
# one block each. A CI test checks that the doc holds this output as it is.
#   bench/validation/columns_table.sh [RESULTS]   (default: the committed results.json)
set -euo pipefail
val=$(cd "$(dirname "$0")" && pwd)
jq -r '.[] | select((.status // "" | startswith("finished")) and (.reading // "" | startswith("pre-registered"))) |
  . as $c | $c.stationarity as $v | ($c.status == "finished") as $stationary |
  def f($x; $n): ($x * pow(10; $n) | round / pow(10; $n) | tostring);
  def pct($x): f($x * 100; 2) + " %";
  def line($what; $x; $n):
    "| \($what) | \(f($x.value; $n)) ± \(f($x.err_replicas; $n)) (\(f($x.err_bootstrap; $n))) | \($x.paper) | " +
    (if $x.target.abs then "± \($x.target.abs)" else "± \($x.target.rel * 100 | round) %" end) +
    " | \(((($x.value - $x.paper) / $x.paper) * 100 * 10 | round / 10)) % | \($x.mark) |";
  "**\($c.paper.theta)°, h \($c.paper.h)** (`\($c.name)`): " +
    (if $stationary then "stationary after \($c.steps) steps"
     else "**a miss: not stationary** after \($c.steps) steps, where its chunks end (registration item 7: not measured; its last three replicas below for information, without marks)" end) +
    "; drifts over the last \($v.window_steps) steps: h \(pct($v.drift.h.value)) ± \(pct($v.drift.h.err)), ⟨v_x⟩ \(pct($v.drift.vx.value)) ± \(pct($v.drift.vx.err)), KE \(pct($v.drift.ke.value)) ± \(pct($v.drift.ke.err)).",
  "",
  "| quantity | mean of 3 replicas ± s/√3 (bootstrap bar) | Table I | target | difference | |",
  "|---|---|---|---|---|---|",
  line("φ_bulk"; $c.phi_bulk; 4),
  line("⟨v_x⟩"; $c.vx; 3),
  line("γ̇τ₀"; $c.gammadot; 4),
  line("I (I_bulk)"; $c.I; 4),
  line("⟨(u_x^inst)²⟩"; $c.u2x; 4),
  line("⟨(u_y^inst)²⟩"; $c.u2y; 4),
  line("⟨(u_z^inst)²⟩"; $c.u2z; 4),
  line("λ_yy(ε = 0.1)"; $c.lambda_yy; 3),
  ""' "${1:-$val/results.json}"
