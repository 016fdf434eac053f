#!/usr/bin/env bash
# One Table I column under the pre-registered conventions (docs/validation.md, "Pre-registration"):
# the authors' base (the type-2 grains of LAMMPS bench/data.chute, tiled), the paper's totals
# counting that base, z from that file's frame, continued from PARENT in resumable chunks with a
# measured replica at the start of every chunk, until the stationarity verdict says stationary.
#
#   nohup bench/validation/column.sh NAME THETA H PARENT [NP] > /dev/null 2>&1 &
#
# NAME e.g. a25h20; H 20 or 40 (9089 or 17 889 grains in all, z_layer 11.5 or 25.0), or 10 (the
# size test of Appendix B: 4689 in all, z_layer 6.0); PARENT a
# data file: a state on fix chute/base's own base (its base is replaced: rebase_state.py) or a
# state of another column (a*.data.gz, already on the authors' base: continued at THETA), or
# the word rheology: a new fill on the authors' base from the mu(I) start (-var rheology 1).
# Every chunk is CHUNK steps (default 1e6): MEASURE steps (default 2e5) measured into repK.h5,
# then the rest unmeasured; after it stationarity.py judges the logs so far (span: the last
# three replicas). It stops once the verdict is "stationary" with three replicas in the window,
# or after MAXCHUNKS chunks (default 12). Rerunning the command resumes after the last finished
# part, and inside a chunk from its newest restart file (every RESTART_EVERY steps, default 2e5).
# SIDE (default 20) is the square base's side in d, a multiple of 20: the counts above are per
# 20 d x 20 d and scale with the area (Appendix B: SIDE=40). LAGS, if set, replaces chute.in's
# lags of the measured replicas (Appendix B: with 10000 steps, its 1 tau0).
# Everything goes to $CHUTECORR_RUNS/columns/NAME (outside git); the script runs from a private
# copy of itself, of inputs/chute.in and of the plugin, so the tree may change meanwhile; a rerun
# whose tree differs from those copies stops, naming them (COPIES=keep: go on with the column's
# own; COPIES=tree: take the tree's).
set -euo pipefail
[ $# -ge 4 ] && [ $# -le 5 ] ||
  { echo "usage: bench/validation/column.sh NAME THETA H PARENT [NP]" >&2; exit 1; }
name=$1 theta=$2 h=$3 parent=$4 np=${5:-1}
here=${CHUTECORR_HERE:-$(cd "$(dirname "$0")/../.." && pwd)}
build=${CHUTECORR_BUILD:-$here/build}  # lmp, chuteplugin.so, data.chute (another build: set it)
runs=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}/columns/$name
chunk=${CHUNK:-1000000} measure=${MEASURE:-200000} maxchunks=${MAXCHUNKS:-12}
restart_every=${RESTART_EVERY:-200000}  # restart files inside a chunk, to resume a stopped one
# resume.sh: step_count, one_run_at_a_time, own_copies, restart_complete, newest_restart (the
# private copy's own, beside it, once the column runs from its copies)
if [ "${CHUTECORR_PRIVATE:-}" = 1 ]; then source "$(dirname "$0")/resume.sh"; else source "$here/bench/resume.sh"; fi
# the name and the sizes, checked before the run folder is made
plain_name name NAME
step_count chunk CHUNK 2
step_count measure MEASURE 1 $(( chunk - 1 ))  # the replica, then the rest of its chunk
step_count maxchunks MAXCHUNKS 1 $(( 2147483647 / chunk ))  # the last chunk ends at a LAMMPS step count
step_count restart_every RESTART_EVERY 0
step_count np NP 1 4096  # (a word was a failed test below: the column ran on one rank, unsaid)
# the totals per 20 d x 20 d count the base (registration item 2); h = 10's from that item's
# N = 289 + 440 h, its layer at mid-pile (Appendix B's registration); checked before the run
# folder is made
case $h in
  10) total=4689 zlayer=6.0 ;;
  20) total=9089 zlayer=11.5 ;;
  40) total=17889 zlayer=25.0 ;;
  *) echo "column.sh: H must be 10, 20 or 40" >&2; exit 2 ;;
esac
side=${SIDE:-20}
if ! [[ $side =~ ^[1-9][0-9]{0,3}$ ]] || (( side % 20 != 0 )); then
  echo "column.sh: SIDE must be a multiple of 20 (d), up to 9980; got '$side'" >&2; exit 2
fi
# a finished column is not run again (a chain of columns may be restarted from its top)
if grep -q "column $name finished" "$runs/progress.log" 2>/dev/null; then
  echo "column.sh: $name finished before ($runs/progress.log); nothing to do" >&2
  exit 0
fi
mkdir -p "$runs"
if [ "${CHUTECORR_PRIVATE:-}" != 1 ]; then
  # one run per column, taken before the private copies below are replaced (the private copy
  # inherits the lock across exec)
  one_run_at_a_time "$runs/column.lock" "column $name is already running"
  # private copies, then run the copy. A column runs on the copies it started with: resumed
  # after the tree changed, it took the tree's input and plugin mid-column without a word (one
  # column, two versions). Copies that differ stop it, unless COPIES=keep or tree says which.
  own_copies "${COPIES:-ask}" "$runs" "$here/bench/validation/column.sh" \
    "$here/bench/validation/rebase_state.py" "$here/bench/validation/stationarity.py" \
    "$here/bench/resume.sh" "$here/inputs/chute.in" "$build/chuteplugin.so"
  # the LAMMPS binary itself, resolved now: build/lmp may later point at another LAMMPS version
  [ -f "$runs/lmp.path" ] || readlink -f "$build/lmp" > "$runs/lmp.path"
  [ -f "$runs/data.chute" ] || cp "$build/data.chute" "$runs/data.chute"
  case $parent in /* | rheology) ;; *) parent=$PWD/$parent ;; esac
  CHUTECORR_PRIVATE=1 CHUTECORR_HERE="$here" exec bash "$runs/column.sh" "$name" "$theta" "$h" "$parent" "$np"
fi
cd "$runs"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
squares=$(( (side / 20) * (side / 20) ))
# the authors' base is a 20 d x 10 d tile (pre-registration item 1): side/20 x side/10 of them
nbase=$(awk -v tiles=$(( (side / 20) * (side / 10) )) '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == 2 && $5 < 20 && $6 < 10 { n++ } END { print tiles * n }' data.chute)
nflow=$(( total * squares - nbase ))
lags=()
[ -n "${LAGS:-}" ] && lags=(-var lags "$LAGS")
lmp=("$(cat lmp.path)")
[ "$np" -gt 1 ] && lmp=(mpirun -np "$np" "$(cat lmp.path)")
common=(-in chute.in -var plugin "$runs/chuteplugin.so" -var theta "$theta" -var h "$h"
  -var lx "$side" -var ly "$side" -var zlayer "$zlayer" -var thermo 10000 -screen none)
echo "$(date -u +%FT%TZ) column $name theta $theta h $h: $nflow flowing + $nbase base grains, parent $parent" >> progress.log
count_type() { zcat -f "$1" | awk -v t="$2" '/^Atoms/ { on = 1; next } /^Velocities/ { exit } on && NF >= 7 && $2 == t { n++ } END { print n + 0 }'; }
# PARENT is read by chunk 0 alone: a column whose chunk 0 is done (one made anew from the
# repository, column_from_git.sh) goes on without it (the parent of another machine, or a new
# mu(I) fill, was looked for, made and never used)
if [ ! -f chunk0.done ] && [ ! -f start.data ]; then
  if [ "$parent" = rheology ]; then
    # PARENT rheology: a new fill on the authors' base started at the mu(I) law's speed (inputs/
    # chute.in -var rheology 1; the protocol study at h = 40, issue #12), not a continuation
    "${lmp[@]}" "${common[@]}" -var bfile data.chute -var btilex 20 -var btiley 10 -var n "$nflow" \
      -var rheology 1 -var run 0 -var out fresh -log log.fresh
    mv fresh.data start.data
    echo "a new fill, mu(I) start (rheology 1)" >> progress.log
  elif [ "$(count_type "$parent" 2)" = "$nbase" ] && [ "$(count_type "$parent" 1)" = "$nflow" ]; then
    zcat -f "$parent" > start.data   # a state of another column: already on the authors' base
    echo "continuing $parent (on the authors' base) at theta $theta" >> progress.log
  else
    python3 rebase_state.py "$parent" data.chute "$nflow" start.data >> progress.log
  fi
fi
for (( k = 0; k < maxchunks; k++ )); do
  [ -f "chunk$k.done" ] && continue
  if [ $k = 0 ]; then from=(-var start start.data -var bfile data.chute -var btilex 20 -var btiley 10)
  else from=(-var restart "chunk$((k - 1)).restart"); fi
  # (a replica whose restart file was cut short by a kill is measured again: h5mode overwrite)
  if ! restart_complete "rep$k.restart"; then
    "${lmp[@]}" "${common[@]}" "${from[@]}" -var measure 1 "${lags[@]}" -var h5mode overwrite -var run "$measure" -var out "rep$k" \
      -var restartevery "$measure" -log "log.rep$k"
    rm -f rep$k.restart.a rep$k.restart.b rep$k.data
  fi
  # the unmeasured part runs up to the chunk's last step, from the newest whole restart file
  # inside it (a run stopped mid-chunk goes on where its last restart file left it; its log is a
  # new one)
  from_file=$(newest_restart "rep$k.restart" "chunk$k.restart.a" "chunk$k.restart.b")
  [ -n "$from_file" ] || { echo "column.sh: no whole restart file for chunk $k" >&2; exit 1; }
  log=log.chunk$k
  if [ "$from_file" != "rep$k.restart" ]; then
    n=0
    while [ -f "log.chunk$k.resume$n" ]; do n=$((n + 1)); done
    log=log.chunk$k.resume$n
    cp "$from_file" "resume$k.restart"
    from_file=resume$k.restart
    echo "$(date -u +%FT%TZ) chunk $k resumed from its restart file" >> progress.log
  fi
  "${lmp[@]}" "${common[@]}" -var restart "$from_file" -var measure 0 -var run "$(( (k + 1) * chunk ))" \
    -var upto 1 -var out "chunk$k" -var restartevery "$(( restart_every ))" -log "$log"
  rm -f "resume$k.restart"
  # the end state of the last chunk (a parent for a neighbouring column); the chunk's restart
  # files go only once it is marked done (a kill before that resumes from them, not the replica)
  gzip -c "chunk$k.data" > state.data.gz.part
  mv state.data.gz.part state.data.gz
  rm -f "chunk$k.data"
  touch "chunk$k.done"
  rm -f chunk$k.restart.a chunk$k.restart.b
  logs=()
  for (( j = 0; j <= k; j++ )); do
    logs+=("log.rep$j" "log.chunk$j")
    for f in log.chunk$j.resume*; do [ -f "$f" ] && logs+=("$f"); done
  done
  python3 stationarity.py --span $(( 3 * chunk )) --json verdict.json "${logs[@]}" > /dev/null
  v=$(python3 -c 'import json; print(json.load(open("verdict.json"))["verdict"])')
  echo "$(date -u +%FT%TZ) chunk $k done ($(( (k + 1) * chunk )) steps): $v" >> progress.log
  [ "$v" = stationary ] && [ $k -ge 2 ] && break
done
echo "$(date -u +%FT%TZ) column $name finished" >> progress.log
