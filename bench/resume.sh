# What a long run needs to stop and go on safely: one run at a time, and the restart file to go
# on from. Sourced by lib.sh and by bench/validation/column.sh (and its private copy).

# one_run_at_a_time LOCKFILE MESSAGE: stops the script, saying MESSAGE, if another run holds
# LOCKFILE. A second run (a chain started twice) would replace the private copies the first
# reads and write the same restart files and logs. An flock on fd 9, kept for the script's life
# and inherited across exec and by its LAMMPS runs; it goes with the process (no stale lock).
one_run_at_a_time() {
  exec 9> "$1"
  flock -n 9 || { echo "${0##*/}: $2 (its lock $1 is held)" >&2; exit 1; }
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
