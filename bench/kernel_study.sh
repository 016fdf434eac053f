#!/usr/bin/env bash
# Correlation kernels: time per frame and error against brute force, over layer size L (5..160 d),
# r spacing dr, component set and fft tolerance. Writes bench/results/kernel_study.tsv and the SVGs
# of docs/benchmarks.md. Pause other runs first for clean timings (pkill -STOP -f "lmp -in").
set -euo pipefail
source "$(dirname "$0")/lib.sh"
kb=$build/bench/kernel_bench
out=$here/bench/results
mkdir -p "$out" "$here/docs/figures"
tsv=$out/kernel_study.tsv
printf 'L\tN\tdr\tcomps\tfftol\tdirect_ms\tfft_ms\tfft5_ms\tbrute_ms\tdirect_err\tfft_err\tauto\n' > "$tsv"
export TSV=1
for L in 5 10 20 40 80 120 160; do "$kb" "$L" >> "$tsv"; done           # size: the crossover
for dr in 0.1 0.5; do DR=$dr "$kb" 20 40 >> "$tsv"; done             # r spacing
COMPS=yy "$kb" 5 10 20 40 80 160 >> "$tsv"                           # one component
for tol in 1e-6 1e-10 1e-13; do FFTOL=$tol "$kb" 20 >> "$tsv"; done # fft accuracy
pt=$build/bench/plot_table
awk -F'\t' 'NR == 1 || ($3 == 0.25 && $4 == "all" && $5 == 1e-08)' "$tsv" > "$out/kernel_size.tsv"
"$pt" "$out/kernel_size.tsv" "$here/docs/figures/kernel_time_vs_size.svg" --x L \
  --y direct_ms,fft_ms,fft5_ms,brute_ms --logx --logy --title "correlation kernels: time per frame (6 components, dr 0.25)" \
  --xlabel "layer side L / d (N = 1.05 L^2 grains)" --ylabel "ms per frame"
awk -F'\t' 'NR == 1 || ($1 == 20 && $3 == 0.25 && $4 == "all")' "$tsv" > "$out/kernel_fftol.tsv"
"$pt" "$out/kernel_fftol.tsv" "$here/docs/figures/kernel_fft_error_vs_time.svg" --x fft_ms \
  --y fft_err --logx --logy --title "fft kernel: error against brute force vs time (L = 20)" \
  --xlabel "ms per frame" --ylabel "max error / peak denominator"
cat "$tsv"
