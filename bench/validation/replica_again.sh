#!/usr/bin/env bash
# One replica of a column measured again from a state of its trajectory, for a replica whose run
# file went with a machine (run files stay outside git; session 19: 23 deg h 20's replicas 5 and
# 6). In the column's run folder, with its own chute.in, plugin and LAMMPS (the private copies
# column.sh made): the state, a data file (gzip or not: a committed inputs/states/NAME.data.gz
# from git history, or the column's state.data.gz), is made a restart file at STEP as
# column_from_git.sh does (contact histories afresh), and the replica is measured from it as
# column.sh measures one (MEASURE steps, default 2e5, the column's theta, h and z_layer) into
# LABEL.h5, its log log.LABEL. archive_column.sh takes it with REPLICAS="... LABEL ...".
#
#   bench/validation/replica_again.sh NAME LABEL STEP STATE
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: bench/validation/replica_again.sh NAME LABEL STEP STATE" >&2; exit 1; }
name=$1 label=$2 step=$3 state=$4
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/columns/$name
measure=${MEASURE:-200000}
source "$(dirname "$0")/../resume.sh"  # plain_name, step_count
plain_name name NAME
step_count measure MEASURE 1
die() { echo "replica_again.sh: $*" >&2; exit 1; }
[ -f "$runs/chute.in" ] && [ -f "$runs/chuteplugin.so" ] && [ -f "$runs/lmp.path" ] ||
  die "$runs holds no column's own copies (chute.in, chuteplugin.so, lmp.path)"
[[ $label =~ ^rep[0-9]+[a-z]*$ ]] || die "LABEL must be rep<K><letters>, e.g. rep5b (got $label)"
[ -e "$runs/$label.h5" ] && die "$runs/$label.h5 exists (a replica is never measured over)"
[[ $step =~ ^[0-9]+$ ]] || die "STEP must be a whole number (got $step)"
state=$(readlink -f "$state")
[ -f "$state" ] || die "no state file $state"
read -r theta h < <(awk '/ column .* theta .* h / { for (i = 1; i < NF; i++) { if ($i == "theta") t = $(i + 1); if ($i == "h") h = $(i + 1) } }
  END { sub(":", "", h); print t, h }' "$runs/progress.log")
case $h in
  20) zlayer=11.5 ;;
  40) zlayer=25.0 ;;
  *) die "the column's h ($h, from its progress.log) must be 20 or 40" ;;
esac
cd "$runs"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lmp=$(cat lmp.path)
common=(-in chute.in -var plugin "$runs/chuteplugin.so" -var theta "$theta" -var h "$h"
  -var zlayer "$zlayer" -var thermo 10000 -screen none)
zcat -f "$state" > "$label.state.data"
"$lmp" "${common[@]}" -var start "$label.state.data" -var bfile data.chute -var btilex 20 \
  -var btiley 10 -var measure 0 -var run 0 -var restartevery 1 -var out "$label.remake" \
  -log "log.$label.make_restart"
printf 'plugin load %s\nread_restart %s\nreset_timestep %s\nwrite_restart %s\n' \
  "$runs/chuteplugin.so" "$label.remake.restart" "$step" "$label.start.restart" > "$label.remake.in"
"$lmp" -in "$label.remake.in" -screen none -log "log.$label.make_restart.step"
rm -f "$label.state.data" "$label.remake".*
"$lmp" "${common[@]}" -var restart "$label.start.restart" -var measure 1 -var h5mode create \
  -var run "$measure" -var out "$label" -var restartevery "$measure" -log "log.$label"
rm -f "$label.start.restart" "$label.restart" "$label.restart.a" "$label.restart.b" "$label.data"
echo "$(date -u +%FT%TZ) $label measured again from $state at step $step (replica_again.sh; contact histories afresh)" >> progress.log
echo "replica_again.sh: $name: $label.h5 from step $step"
