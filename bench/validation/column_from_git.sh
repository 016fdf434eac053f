#!/usr/bin/env bash
# A column's run folder made anew from what the repository keeps, on a machine without it (the
# run folder and its restart files stay outside git and go with the machine: sessions 7 and 15).
# From inputs/states/NAME.data.gz and NAME.steps (the end state of the last finished chunk, kept
# by archive_column.sh) and the logs in bench/validation/logs/columns/NAME/: the chunks up to
# that step marked done with their logs, and chunk(K-1).restart remade from the data file at that
# step (the grains' positions and velocities; contact histories start afresh, as LAMMPS's data
# files do not hold them). Then bench/validation/column.sh NAME ... goes on with chunk K. The
# logs of a chunk after the state (archived mid-chunk) are not copied: that chunk runs again.
#
#   bench/validation/column_from_git.sh NAME THETA H
#
# Run it from the tree whose column.sh, chute.in and plugin (CHUTECORR_BUILD) the column goes on
# with; CHUNK as the column's (default 1e6).
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: bench/validation/column_from_git.sh NAME THETA H" >&2; exit 1; }
name=$1 theta=$2 h=$3
here=${CHUTECORR_HERE:-$(cd "$(dirname "$0")/../.." && pwd)}
build=${CHUTECORR_BUILD:-$here/build}
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/columns/$name
chunk=${CHUNK:-1000000}
source "$here/bench/resume.sh"  # plain_name, step_count
plain_name name NAME
step_count chunk CHUNK 1  # (1e6 would be an arithmetic error below)
logs=$here/bench/validation/logs/columns/$name
state=$here/inputs/states/$name.data.gz
die() { echo "column_from_git.sh: $*" >&2; exit 1; }
[ -f "$state" ] && [ -f "$here/inputs/states/$name.steps" ] || die "no committed state of $name ($state)"
[ -f "$logs/progress.log" ] || die "no archived logs of $name ($logs)"
grep -q "column $name finished" "$logs/progress.log" && die "$name is finished: nothing to go on with"
# a run folder that exists may be a live one: never written over
[ -e "$runs" ] && die "$runs exists already (a column's own run folder is never replaced)"
case $h in
  20) zlayer=11.5 ;;
  40) zlayer=25.0 ;;
  *) die "H must be 20 or 40" ;;
esac
steps=$(cat "$here/inputs/states/$name.steps")
done_chunks=$(( steps / chunk ))
[ $(( done_chunks * chunk )) = "$steps" ] && [ "$done_chunks" -ge 1 ] ||
  die "$name's state is at step $steps, not at the end of a chunk of $chunk"
for (( k = 0; k < done_chunks; k++ )); do
  [ -f "$logs/log.rep$k" ] && [ -f "$logs/log.chunk$k" ] || die "the logs of chunk $k are not archived"
done
mkdir -p "$runs.part"
cd "$runs.part"
for (( k = 0; k < done_chunks; k++ )); do
  cp "$logs/log.rep$k" "$logs/log.chunk$k" .
  for f in "$logs/log.chunk$k".resume*; do [ -f "$f" ] && cp "$f" .; done
  touch "chunk$k.done"
done
cp "$logs/progress.log" .
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lmp=$(readlink -f "$build/lmp")
zcat "$state" > remake.state.data
# the state through the column's own input, as its first chunk began (run 0: the scene only)
"$lmp" -in "$here/inputs/chute.in" -var plugin "$build/chuteplugin.so" -var theta "$theta" \
  -var h "$h" -var zlayer "$zlayer" -var thermo 10000 -screen none -var start remake.state.data \
  -var bfile "$build/data.chute" -var btilex 20 -var btiley 10 -var measure 0 -var run 0 \
  -var restartevery 1 -var out remake -log log.make_restart
restart=chunk$(( done_chunks - 1 )).restart
printf 'plugin load %s\nread_restart remake.restart\nreset_timestep %s\nwrite_restart %s\n' \
  "$build/chuteplugin.so" "$steps" "$restart" > remake.in
"$lmp" -in remake.in -screen none -log log.make_restart.step
rm -f remake.state.data remake.restart remake.restart.a remake.restart.b remake.data remake.in
echo "$(date -u +%FT%TZ) run folder made anew from the repository (column_from_git.sh): $restart remade from inputs/states/$name.data.gz at step $steps (contact histories afresh; log.make_restart); the chunks after it run again" >> progress.log
cd ..
mv "$runs.part" "$runs"
echo "column_from_git.sh: $name: $done_chunks chunks done, $restart at step $steps; go on with bench/validation/column.sh $name $theta $h PARENT (PARENT is not read: chunk 0 is done)"
