#!/usr/bin/env bash
# Keeps a column's progress in the repository, so that another machine can go on with it: the end
# state of its last finished chunk as inputs/states/NAME.data.gz (+ NAME.steps), its thermo logs,
# progress and verdict in bench/validation/logs/columns/NAME/ (absolute paths replaced by
# $CHUTECORR_RUNS, $CHUTECORR_CACHE, $HOME). Run files and restart files stay outside git. A
# finished column also gets its result: replicas.md and replicas.json, `fitcorr table` of its last
# three replica run files with --replicas (the registration's numbers and bars, docs/validation.md).
# Commit a state only when it changed meaningfully (at most once per column per session).
# REPLICAS="rep5b rep7 rep8" names the three instead, where a replica's run file was lost and
# measured again (replica_again.sh; docs/validation.md says which column and why).
#   bench/validation/archive_column.sh NAME
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
[ $# -eq 1 ] || { echo "usage: bench/validation/archive_column.sh NAME" >&2; exit 1; }
name=$1
plain_name name NAME  # (bench/resume.sh: ../x filed its state and logs outside inputs/states)
runs=$runs_root/columns/$name
[ -f "$runs/state.data.gz" ] || { echo "archive_column.sh: $name has no finished chunk yet" >&2; exit 1; }
done_chunks=$(ls "$runs"/chunk*.done 2>/dev/null | wc -l)
chunk=${CHUNK:-1000000}
step_count chunk CHUNK 1  # (bench/resume.sh: 1e6 would be an arithmetic error below)
# every file is written whole or not at all (write_whole, bench/lib.sh): a copy or a fitcorr that
# fails part way (a full disk, a damaged replica) leaves the archive's previous file as it was
write_whole "$here/inputs/states/$name.data.gz" cat "$runs/state.data.gz"
write_whole "$here/inputs/states/$name.steps" echo $(( done_chunks * chunk ))
out=$here/bench/validation/logs/columns/$name
mkdir -p "$out"
# (LAMMPS's warnings name the plugin's source files by the path it was built from)
scrub() { sed -e "s|${CHUTECORR_RUNS:-$HOME/chutecorr-runs}|\$CHUTECORR_RUNS|g" \
  -e "s|${CHUTECORR_CACHE:-$HOME/.cache/chutecorr}|\$CHUTECORR_CACHE|g" -e "s|$here/|\$CHUTECORR_SOURCE/|g" \
  -e "s|$HOME|\$HOME|g" "$1"; }
# A log LAMMPS has not ended ("Total wall time") with no resume log after it is the chunk's or
# replica's that runs now (or was cut short and has not gone on yet): it is left out, since the
# state kept is that of the last finished chunk, and column_from_git.sh runs that chunk again. A
# cut log that a log.NAME.resumeN follows is the record of the steps before the cut, and is kept.
running_log() {
  grep -q "Total wall time" "$1" && return 1
  local next=$1.resume0
  [[ $1 == *.resume* ]] && next=${1%.resume*}.resume$(( ${1##*.resume} + 1 ))
  [ ! -e "$next" ]
}
for f in "$runs"/log.* "$runs"/progress.log "$runs"/verdict.json; do
  [ -f "$f" ] || continue
  if [[ ${f##*/} == log.* ]] && running_log "$f"; then
    echo "archive_column.sh: $name: ${f##*/} left out (running, or cut short without a resume log)"
    continue
  fi
  write_whole "$out/$(basename "$f")" scrub "$f"
done
if grep -q "column $name finished" "$runs/progress.log" 2>/dev/null; then
  last=$(( done_chunks - 1 ))
  reps=("$runs/rep$(( last - 2 )).h5" "$runs/rep$(( last - 1 )).h5" "$runs/rep$last.h5")
  if [ -n "${REPLICAS:-}" ]; then
    read -r -a named <<< "$REPLICAS"
    [ ${#named[@]} = 3 ] || { echo "archive_column.sh: REPLICAS names ${#named[@]} replicas, not 3" >&2; exit 1; }
    reps=("${named[@]/#/$runs/}")
    reps=("${reps[@]/%/.h5}")
  fi
  for r in "${reps[@]}"; do
    [ -f "$r" ] || { echo "archive_column.sh: no replica run file $r (lost? replica_again.sh, REPLICAS)" >&2; exit 1; }
  done
  table() { (cd "$runs" && "$build/fitcorr" table "${reps[@]##*/}" --replicas "$@"); }
  write_whole "$out/replicas.md" table
  write_whole "$out/replicas.json" table --format json
fi
echo "archive_column.sh: $name: $done_chunks chunks ($(cat "$here/inputs/states/$name.steps") steps)"
