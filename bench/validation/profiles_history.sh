#!/usr/bin/env bash
# (e) Profiles before and after: the committed states of a row at several equilibration lengths
# (from git history, inputs/states/ROW.data.gz), each measured for 2e4 steps (profiles, <v_x>,
# gdot at z_layer); a table and docs/figures/equilibration_ROW_vx.svg (v_x(z) per state).
#   bench/validation/profiles_history.sh ROW THETA [COMMIT...]   (default: every commit of the state)
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
row=$1 theta=$2; shift 2
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/profiles/$row
mkdir -p "$runs"
cd "$runs"
private_copies
commits=("$@")
[ ${#commits[@]} -gt 0 ] || mapfile -t commits < <(git -C "$here" log --format=%h -- "inputs/states/$row.data.gz" | tac)
printf 'steps\tvx\tgammadot\tphi_bulk\n'
names=()
for c in "${commits[@]}"; do
  git -C "$here" show "$c:inputs/states/$row.data.gz" > "state_$c.data.gz"
  steps=$( { zcat "state_$c.data.gz" || true; } | head -1 | sed "s/.*timestep = //")
  [ -f "p$steps.h5" ] || "$build/lmp" -in chute.in -var plugin "$runs/chuteplugin.so" \
    -var start "state_$c.data.gz" -var theta "$theta" -var run 20000 -var measure 1 -var h5mode overwrite \
    -var lags "200" -var block 20 -var thermo 10000 -var out "p$steps" -log "p$steps.log" -screen none
  "$build/fitcorr" fit --format json --bootstrap 0 "p$steps.h5" 2>/dev/null > "p$steps.json"
  jq -r --arg s "$steps" '[$s, .vx.value, .gammadot.value, .phi_bulk.value] | @tsv' "p$steps.json"
  names+=("$steps")
done
# v_x(z) of every state side by side
tsv=$here/bench/results/equilibration_$row.tsv
{
  printf 'z'; for s in "${names[@]}"; do printf '\tvx_%s' "$s"; done; printf '\n'
  jq -rn --argjson n "${#names[@]}" '[inputs] as $all | range(0; ($all[0].profile.z | length)) as $i |
    [$all[0].profile.z[$i]] + [$all[] | .profile.vx[$i]] | map(tostring) | join("\t")' $(for s in "${names[@]}"; do echo "p$s.json"; done)
} > "$tsv"
ys=$(for s in "${names[@]}"; do printf 'vx_%s,' "$s"; done); ys=${ys%,}
"$build/bench/plot_table" "$tsv" "$here/docs/figures/equilibration_${row}_vx.svg" --x z --y "$ys" \
  --title "$row: v_x(z) of the states after N equilibration steps (2e4 steps each)" \
  --xlabel "z / d" --ylabel "v_x / sqrt(g d)"
