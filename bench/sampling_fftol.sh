#!/usr/bin/env bash
# Sampling interval and fft tolerance against the error (issue #12, item 5): one run from a state,
# three measurements of the same trajectory (so that their differences are the settings', not
# the flow's): (a) the paper's every 100 steps, fftol 1e-8 (chute.in's own); (b) every 200 steps,
# blocks of 50 samples (the same 1 tau0 blocks); (c) every 100 steps, fftol 1e-4. fitcorr fit of
# each: lambda_yy(eps = 0.1), its bootstrap bar, and <v_x>, gamma-dot, <(u_y^inst)^2>.
#   bench/sampling_fftol.sh [STATE] [THETA] [STEPS] [NP]   (default t25h20, 25, 100000 = 10 tau0, 1)
# Writes bench/results/sampling_fftol.tsv.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
state=${1:-$here/inputs/states/t25h20.data.gz} theta=${2:-25} steps=${3:-100000} np=${4:-1}
run_folder bench/sampling_fftol
private_copies
lammps_command "$np"
cat > settings.inc <<'INC'
# (b) every 200 steps, (c) fftol 1e-4: the same layer and lags as chute.in's own measurement
compute l200 flow chute/layer every 200 lags ${lags} bulk ${zlayer} 0.5
compute c200 flow chute/corr l200 dr ${dr} width ${width} method ${method} components all
fix h200 flow chute/h5 200 50 every200.h5 corr c200 mode overwrite
compute lft flow chute/layer every ${every} lags ${lags} bulk ${zlayer} 0.5
compute cft flow chute/corr lft dr ${dr} width ${width} method fft fftol 1e-4 components all
fix hft flow chute/h5 ${every} ${block} fftol1e-4.h5 corr cft mode overwrite
INC
"${lmp[@]}" -in chute.in -var plugin "$runs/chuteplugin.so" -var start "$state" -var theta "$theta" \
  -var measure 1 -var method fft -var h5mode overwrite -var run "$steps" -var out every100 \
  -var extra settings.inc -var thermo 10000 -log log.run -screen none
tsv=$res/sampling_fftol.tsv
printf 'setting\tsamples\tlambda_yy\tlambda_yy_err\tvx\tgdot\tu2_inst_y\n' > "$tsv"
for f in every100 every200 fftol1e-4; do
  "$build/fitcorr" fit --format json --bootstrap 200 "$f.h5" |
    jq -r --arg s "$f" '[$s, .samples, .lambda_yy.value, .lambda_yy.err, .vx.value, .gammadot.value,
      .u2_inst.value[1]] | @tsv' >> "$tsv"
done
cat "$tsv"
