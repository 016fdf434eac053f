# What a long run needs to stop and go on safely: one run at a time, its own copies of what it
# reads, and the restart file to go on from. Sourced by lib.sh and by bench/validation/column.sh
# (and its private copy).

# one_run_at_a_time LOCKFILE MESSAGE: stops the script, saying MESSAGE, if another run holds
# LOCKFILE. A second run (a chain started twice) would replace the private copies the first
# reads and write the same restart files and logs. An flock on fd 9, kept for the script's life
# and inherited across exec and by its LAMMPS runs; it goes with the process (no stale lock).
# A serial lmp's MPI_Init (Open MPI's singleton) starts an orted that inherits the lock too and
# outlives lmp by a moment (17-50 ms here), so a run started just after an earlier one ended could
# find the lock held (CI did, once): the lock is waited for RUN_LOCK_WAIT seconds (default 2)
# before the run is refused. (The kill-and-resume tests set 0 for the second start they make
# while the first runs: each second waited there is a second more of the run they kill.)
one_run_at_a_time() {
  exec 9> "$1"
  flock -w "${RUN_LOCK_WAIT:-2}" 9 || { echo "${0##*/}: $2 (its lock $1 is held)" >&2; exit 1; }
}

# own_copies POLICY DIR SOURCE...: DIR holds a private copy of each SOURCE (by its base name), so
# that a running job never reads a file the tree may change. Each copy is a new file renamed into
# place: a job still reading the old one (LAMMPS reads its input line by line) keeps it, and none
# sees a file half written (an in-place cp truncates first: a line read then is an early EOF).
# Copies that differ from their sources (the tree changed since the run started) are handled by
# POLICY: tree takes the tree's, keep goes on with the run's own, ask stops naming them (a
# resumed long run would otherwise run its rest on another version, without a word).
own_copies() {
  local policy=$1 dir=$2 src own differ=()
  shift 2
  case $policy in
    tree | keep | ask) ;;
    *) echo "${0##*/}: COPIES must be tree, keep or ask, got '$policy'" >&2; exit 2 ;;
  esac
  mkdir -p "$dir"
  for src; do
    own=$dir/${src##*/}
    if [ -f "$own" ] && ! cmp -s "$src" "$own"; then differ+=("${src##*/}"); fi
  done
  if [ ${#differ[@]} -gt 0 ]; then
    case $policy in
      tree) ;;
      keep) echo "${0##*/}: goes on with its own ${differ[*]} in $dir (the tree's differ)" >&2 ;;
      ask)
        echo "${0##*/}: the run's own ${differ[*]} in $dir differ from the tree's (the tree" \
          "changed since it started): COPIES=keep goes on with its own, COPIES=tree takes the" \
          "tree's from here on" >&2
        exit 2
        ;;
    esac
  fi
  for src; do
    own=$dir/${src##*/}
    [ -f "$own" ] && [ "$policy" = keep ] && continue
    replace_file "$src" "$own"
  done
}

# replace_file SOURCE DEST: DEST becomes a copy of SOURCE by a rename (a new inode, never a
# half-written file; the old one lives on for whoever has it open)
replace_file() {
  local tmp
  tmp=$(mktemp "$2.XXXXXX")
  cp "$1" "$tmp" && chmod 644 "$tmp" && mv -f "$tmp" "$2" || { rm -f "$tmp"; return 1; }
}

# LAMMPS writes a restart file in place and its magic string last (write_restart; read_restart's
# check_eof_magic refuses a file without it: "Incomplete or corrupted LAMMPS restart file"), so a
# run killed while it writes one leaves a file that is both the newest and unreadable. Going on
# from the newest file by its time alone would then fail at every retry.

# restart_complete FILE: true if FILE ends in LAMMPS's magic string (a whole restart file)
restart_complete() {
  [ -f "$1" ] && [ "$(tail -c 16 "$1" | tr -d '\0')" = "LammpS RestartT" ]
}

# newest_restart FILE...: prints the newest of the complete files among them (nothing if none)
newest_restart() {
  local f newest=""
  for f; do
    if restart_complete "$f" && { [ -z "$newest" ] || [ "$f" -nt "$newest" ]; }; then newest=$f; fi
  done
  printf '%s' "$newest"
}

# plain_name VAR LABEL: the variable VAR (given by the user as LABEL, e.g. NAME) must be a plain
# name, since the script makes paths of it (a run folder, inputs/states/NAME.data.gz, an archive):
# letters, digits, . _ -, not starting with . or -. A NAME of ../x (or a/b) put a column's run
# folder, its state or its archive outside the folders meant for them.
plain_name() {
  local value=${!1}
  [[ $value =~ ^[A-Za-z0-9][A-Za-z0-9._-]*$ ]] && return 0
  echo "${0##*/}: $2 must be a plain name (letters, digits, . _ -; not starting with . or -), got '$value'" >&2
  exit 2
}

# decimal_number VAR LABEL LOW HIGH: the variable VAR (LABEL to the user) must be a number written
# in decimals (25, 20.5, .5: no sign, exponent or word) above LOW and below HIGH, else the script
# stops naming LABEL. hstop_driver.sh's LIMIT_TAU abc ran its piles 0 steps and filed them as
# undecided, exit 0; THETA abc and LIMIT_TAU -1 ended in exit 1 with the cause only in a log.
decimal_number() {
  local value=${!1}
  if [[ $value =~ ^([0-9]{1,9}([.][0-9]{0,9})?|[.][0-9]{1,9})$ ]] &&
    awk -v v="$value" -v lo="$3" -v hi="$4" 'BEGIN { exit !(v + 0 > lo + 0 && v + 0 < hi + 0) }'; then
    return 0
  fi
  echo "${0##*/}: $2 must be a number in decimals above $3 and below $4, got '$value'" >&2
  exit 2
}

# step_count VAR LABEL MIN [MAX]: the variable VAR (given by the user as LABEL, an environment
# variable such as CHUNK) must be a whole number in decimal digits from MIN to MAX (default
# 2147483647, the most steps one LAMMPS run takes, as inputs/chute.in checks), else the script
# stops naming LABEL. VAR is rewritten without leading zeros (bash's arithmetic reads 010 as 8).
# Bash's own arithmetic took CHUNK=1e6 for an error inside one command and went on with the next:
# column.sh ran replica 0 alone, wrote "column finished" and ended with exit 0.
step_count() {
  local var=$1 label=$2 min=$3 max=${4:-2147483647} value=${!1}
  if ! [[ $value =~ ^[0-9]{1,10}$ ]] || (( 10#$value < min || 10#$value > max )); then
    local hint=""
    [[ $value =~ ^[0-9.]+[eE][+-]?[0-9]+$ ]] && hint=" (in digits: 1e6 is 1000000)"
    echo "${0##*/}: $label must be a whole number from $min to $max$hint, got '$value'" >&2
    exit 2
  fi
  printf -v "$var" '%d' "$(( 10#$value ))"
}
