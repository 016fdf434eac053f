# Which LAMMPS restart file a stopped run may go on from. Sourced by lib.sh and, from its private
# copy, by bench/validation/column.sh.
#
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
