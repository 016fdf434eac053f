#!/usr/bin/env bash
# An equilibration protocol against the Bagnold start (issue #12, item 2): the scene of
# bench/time_to_steady.sh (10 d x 10 d, h = 20, 25 degrees, seed 12345, Bagnold V = 9.2), but its
# first FAST tau0 at 4 dt (inputs/chute.in -var fast), then REST tau0 at dt = 1e-4. Its kinetic
# energy per grain against the archived Bagnold series (bench/results/time_to_steady_series.tsv,
# all at dt = 1e-4): the time and the steps until the 10-sample running mean stays >= 90 % and
# 95 % of the Bagnold run's final level (25.85), and the level at the end.
#   bench/protocol_fast.sh [FAST_TAU] [REST_TAU]     (default 100 and 50)
# Writes bench/results/protocol_fast.tsv (the series) and prints the summary. REFERENCE=1 also
# reruns the Bagnold start at dt for the same FAST + REST tau0 and compares the end states: the
# means of h, <v_x> and the kinetic energy over the last 30 tau0 of each
# (bench/results/protocol_fast_end.tsv).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
fast=${1:-100} rest=${2:-50}
run_folder bench/protocol_fast
private_copies
n1=$(awk -v t="$fast" 'BEGIN { printf "%d", t / 4e-4 }')
"$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx 10 -var ly 10 -var h 20 \
  -var theta 25 -var bagnold 9.2 -var fast "$fast" -var run "$(awk -v t="$rest" 'BEGIN { printf "%d", t / 1e-4 }')" \
  -var thermo 2500 -var out fast -log fast.log -screen none
# steps -> tau0: the first n1 steps at 4e-4, the rest at 1e-4; one sample per 10 tau0 ... as the
# reference (every 1 tau0: keep the samples on whole tau0)
awk -v n1="$n1" '/^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
  on && NF > 8 && $1 ~ /^[0-9]+$/ { s = $1; t = (s <= n1 ? s * 4e-4 : n1 * 4e-4 + (s - n1) * 1e-4)
    if (t == int(t + 1e-9) && !(t in seen)) { seen[t] = 1; print t, s, $7 } }' fast.log > fast.ke
tsv=$res/protocol_fast.tsv
{ printf 't_tau\tsteps\tke_fast\tke_bagnold\n'
  awk 'FNR == NR { if (FNR > 1) b[$1] = $3; next } { printf "%s\t%s\t%s\t%s\n", $1, $2, $3, ($1 in b ? b[$1] : "nan") }' \
    "$res/time_to_steady_series.tsv" fast.ke; } > "$tsv"
plateau=${PLATEAU:-25.85}
for col in 3 4; do
  awk -F'\t' -v p="$plateau" -v c=$col 'NR > 1 && $c != "nan" { n++; t[n] = $1; s[n] = $2; k[n] = $c } END {
    t90 = -1; t95 = -1
    for (i = 10; i <= n; i++) { m = 0; for (j = i - 9; j <= i; j++) m += k[j]; m /= 10
      if (m < 0.90 * p) t90 = -1; else if (t90 < 0) { t90 = t[i]; s90 = s[i] }
      if (m < 0.95 * p) t95 = -1; else if (t95 < 0) { t95 = t[i]; s95 = s[i] } }
    name = c == 3 ? "fast" : "bagnold"
    if (c == 4) { s90 = t90 * 1e4; s95 = t95 * 1e4 }
    printf "%s: >= 90 %% after %s tau0 (%s steps), >= 95 %% after %s tau0 (%s steps), %.2f at %s tau0\n",
      name, (t90 < 0 ? "never" : t90), (t90 < 0 ? "-" : s90), (t95 < 0 ? "never" : t95), (t95 < 0 ? "-" : s95), k[n], t[n] }' "$tsv"
done
if [ "${REFERENCE:-0}" = 1 ]; then
  "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" -var lx 10 -var ly 10 -var h 20 \
    -var theta 25 -var bagnold 9.2 -var run "$(awk -v t="$fast" -v r="$rest" 'BEGIN { printf "%d", (t + r) / 1e-4 }')" \
    -var thermo 10000 -var out reference -log reference.log -screen none
  end=$res/protocol_fast_end.tsv
  printf 'start\tlast_tau\th\tvx\tke\n' > "$end"
  for run in fast reference; do
    # thermo rows of the last 30 tau0 (h $3, <v_x> $5, KE $7), in tau0 as above
    awk -v n1="$([ $run = fast ] && echo "$n1" || echo 0)" -v total="$(awk -v t="$fast" -v r="$rest" 'BEGIN { print t + r }')" -v name=$run '
      /^ *Step/ { on = 1; next } /^Loop/ { on = 0 }
      on && NF > 8 && $1 ~ /^[0-9]+$/ { s = $1; t = (s <= n1 ? s * 4e-4 : n1 * 4e-4 + (s - n1) * 1e-4)
        if (t > total - 30 + 1e-9) { n++; h += $3; v += $5; k += $7 } }
      END { printf "%s\t30\t%.4f\t%.4f\t%.3f\n", name, h / n, v / n, k / n }' $run.log >> "$end"
  done
  cat "$end"
fi
