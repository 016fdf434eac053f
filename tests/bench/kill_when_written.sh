# Sourced by the kill-and-resume tests (they define fail and pid, and their exit trap kills the
# session in $pid if one is left).
#   kill_when_written FILE SECONDS OUT CMD...
# starts CMD in a session of its own (its output to OUT), waits until FILE exists and LAMMPS has
# closed it, then kills the whole session and waits until it is gone: a long run stopped part way,
# as at a session's end.
kill_when_written() {
  local file=$1 seconds=$2 out=$3 i
  shift 3
  setsid "$@" > "$out" 2>&1 &
  pid=$!
  for ((i = 0; i < 10 * seconds; i++)); do [ -f "$file" ] && break; sleep 0.1; done
  [ -f "$file" ] || fail "no $file after $seconds s: $(cat "$out")"
  sleep 0.5  # the file is whole once LAMMPS has closed it
  ${before_kill:-true}  # a check of the caller's while the run is going
  kill -- -"$pid"
  wait "$pid" 2>/dev/null || true
  # and until every process of the session is gone: LAMMPS inherits the driver's one-run lock and
  # may outlive the shell by a moment under load, so a restart at once was refused (a flaky fail)
  for ((i = 0; i < 300; i++)); do pgrep -s "$pid" > /dev/null || break; sleep 0.1; done
  pgrep -s "$pid" > /dev/null && fail "the killed run's processes outlived 30 s: $(pgrep -a -s "$pid")"
  pid=
}
