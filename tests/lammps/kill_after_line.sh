#!/usr/bin/env bash
# kill_after_line.sh FILE TEXT SECONDS CMD...: runs CMD, waits until FILE holds TEXT (at most
# SECONDS, or until CMD ends), then kills CMD with SIGKILL; exits as CMD did (137: killed). A kill
# at a point of the run, not after a time (on a slow or loaded machine a time was too short).
# KILL_SIGNAL (default KILL) and KILL_DELAY (seconds after TEXT appeared, default 0) change the
# signal and when it is sent.
file=$1 text=$2 seconds=$3
shift 3
"$@" &
pid=$!
for ((i = 0; i < 10 * seconds; i++)); do
  grep -qs "$text" "$file" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
sleep "${KILL_DELAY:-0}"
kill -"${KILL_SIGNAL:-KILL}" "$pid" 2>/dev/null
wait "$pid"
