#!/usr/bin/env bash
# Equilibrate one chute scene in resumable chunks, in the background if you like:
#   nohup bench/equilibrate.sh NAME THETA N BAGNOLD [TOTAL_STEPS] [NP] > /dev/null &
# NAME e.g. t25h20; N flowing grains (9089 for h=20, 17889 for h=40); BAGNOLD the surface speed
# of the start profile. Restart files and logs go to $CHUTECORR_RUNS/NAME (outside git); after each
# chunk the state is written as inputs/states/NAME.data.gz, which later runs and tests start from.
# LX, LY (default 20) set the base size; STATES (default inputs/states) where states are kept.
# Rerunning the same command resumes after the last finished chunk: from the restart file in
# $CHUTECORR_RUNS/NAME if there is one (contact history included), else from the committed state
# inputs/states/NAME.data.gz and its step count inputs/states/NAME.steps (another machine).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
[ $# -ge 4 ] && [ $# -le 6 ] ||
  { echo "usage: bench/equilibrate.sh NAME THETA N BAGNOLD [TOTAL_STEPS] [NP]" >&2; exit 1; }
name=$1 theta=$2 n=$3 bagnold=$4 total=${5:-10000000} np=${6:-1}
chunk=${CHUNK:-500000}
plain_name name NAME  # (bench/resume.sh: its run folder and inputs/states/NAME.data.gz)
step_count chunk CHUNK 1  # (bench/resume.sh: 1e6 would be an arithmetic error below)
# (a TOTAL_STEPS of 1e7 made the test of the loop below an error, which never ended the loop)
step_count total TOTAL_STEPS 1 9999999999
lx=${LX:-20} ly=${LY:-20}
h=$(awk -v n="$n" -v a="$lx" -v b="$ly" 'BEGIN { h = n / (a * b * 1.136); print (h > 30 ? 40 : (h > 15 ? 20 : 10)) }')
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/$name
states=${STATES:-$here/inputs/states}
mkdir -p "$runs" "$states"
lammps_command "$np"
cd "$runs"
if [ ! -f last.restart ] && [ -f "$states/$name.data.gz" ] && [ -f "$states/$name.steps" ]; then
  cp "$states/$name.steps" steps
  resume_data="$states/$name.data.gz"
fi
# private copies of the plugin and the input: rebuilding build/ or editing inputs/chute.in while
# this runs must not break a chunk (LAMMPS reads its input file as it goes)
cp --remove-destination "$build/chuteplugin.so" "$runs/chuteplugin.so"
cp "$here/inputs/chute.in" "$runs/chute.in"
while :; do
  done_steps=$(cat steps 2>/dev/null || echo 0)
  [ "$done_steps" -ge "$total" ] && break
  k=$(( done_steps / chunk ))
  if [ -f last.restart ]; then from=(-var restart last.restart)
  elif [ -n "${resume_data:-}" ]; then from=(-var start "$resume_data")
  else from=(); fi
  "${lmp[@]}" -in "$runs/chute.in" -var theta "$theta" -var n "$n" -var h "$h" -var lx "$lx" -var ly "$ly" \
    -var bagnold "$bagnold" -var run "$chunk" -var thermo 10000 -var out "chunk$k" \
    -var plugin "$runs/chuteplugin.so" -var measure 0 "${from[@]}" -log "log.chunk$k" -screen none \
    -var restartevery "$chunk"
  # chute.in wrote chunk$k.data and chunk$k.restart (the end state, contact history included)
  mv "chunk$k.restart" last.restart
  write_whole "$states/$name.data.gz" gzip -c "chunk$k.data"
  rm -f "chunk$k.data" chunk$k.restart.*
  echo $(( done_steps + chunk )) > steps
  write_whole "$states/$name.steps" cat steps
done
