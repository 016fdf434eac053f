# The preamble the bench scripts share; each sources it after its own `set` line:
#   source "$(dirname "$0")/lib.sh"        (bench/validation: "$(dirname "$0")/../lib.sh")
# It defines `here` (the tree), `build` (its build folder), `res` (bench/results, the archived tables) and, on request, a run
# folder outside git, a scratch folder, the LAMMPS command for NP ranks and private copies of
# the input and the plugin (a running job must not read files that the tree may change).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CHUTECORR_BUILD:-$here/build}  # lmp, chuteplugin.so, fitcorr (another build: set it)
res=$here/bench/results
runs_root=${CHUTECORR_RUNS:-$HOME/chutecorr-runs}
# Open MPI refuses root unless told; CI runs as root
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# one_run_at_a_time, restart_complete, newest_restart (a long run stopped and going on)
source "$here/bench/resume.sh"

# run_folder NAME [shared]: $runs = $CHUTECORR_RUNS/NAME (made), the current folder; bench/results
# made. One run of a study at a time: a second one (a study started twice) would replace the
# private copies the first reads and append the same rows. A driver that runs several jobs at
# once in one folder (`shared`: bench/hstop_driver.sh, one per angle) takes its own lock per job.
run_folder() {
  runs=$runs_root/$1
  mkdir -p "$runs" "$res"
  cd "$runs"
  [ "${2:-}" = shared ] || one_run_at_a_time "$runs/study.lock" "${0##*/} is already running in $runs"
}

# scratch_folder: $work, a fresh temporary folder removed on exit, the current folder
scratch_folder() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cd "$work"
}

# lammps_command NP: the array lmp, LAMMPS on NP ranks (mpirun only for NP > 1)
lammps_command() {
  local np=${1:-1}
  step_count np NP 1 4096  # (a word was a failed test: one rank, unsaid)
  lmp=("$build/lmp")
  if [ "$np" -gt 1 ]; then lmp=(mpirun -np "$np" "$build/lmp"); fi
}

# private_copies [DIR]: chute.in and chuteplugin.so of the tree, copied into DIR (default: the
# current folder) by own_copies (bench/resume.sh): renamed into place; copies that differ from
# the tree's are replaced (COPIES=keep keeps them, COPIES=ask stops), as a rerun of a study
# after a change of the tree wants.
private_copies() {
  own_copies "${COPIES:-tree}" "${1:-.}" "$here/inputs/chute.in" "$build/chuteplugin.so"
}

# write_whole DEST CMD...: CMD's standard output becomes DEST, written under DEST.part and renamed
# once CMD has ended well; a CMD that fails part way (a full disk, a damaged input) leaves DEST as
# it was (the shell's `> DEST` had cut it to what CMD printed), removes DEST.part and returns
# CMD's status (under set -e the script stops)
write_whole() {
  local dest=$1 status=0
  shift
  "$@" > "$dest.part" || status=$?
  if [ "$status" = 0 ]; then mv "$dest.part" "$dest"; else rm -f "$dest.part"; fi
  return "$status"
}

# table_columns: the replicas.json of each finished Table I column that counts as a result, one
# per line: the columns are aNAME (collect.sh: another run kept the same way, issue #12's protocol
# row p23h40, is none), and a column ended without a stationary verdict is a miss, no result
# (registration item 7). The one choice columns_figures.sh and appendix_a.sh draw from.
table_columns() {
  local f
  for f in "$here"/bench/validation/logs/columns/a*/replicas.json; do
    [ -f "$f" ] || continue
    [ "$(jq -r .verdict "$(dirname "$f")/verdict.json")" = stationary ] || continue
    printf '%s\n' "$f"
  done
}
