#!/bin/sh
# Stops the players and the coach that scripts/start-team.sh recorded, and only those.
#   scripts/kill-team.sh [TEAM ...]     (default: every team recorded in the pid folder)
# Each process gets SIGTERM (players and coach say (bye), close their logs and exit); the script
# waits up to 5 s for them, then SIGKILLs what is left. PIDs that are gone are skipped.
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
piddir=${UNISON_PID_DIR:-$here/logs/pids}
if [ $# -eq 0 ]; then
  set -- $(ls "$piddir" 2>/dev/null | sed -n 's/\.pids$//p')
fi
stopped=
for team in "$@"; do
  f=$piddir/$team.pids
  [ -f "$f" ] || { echo "kill-team.sh: no pid file for $team" >&2; continue; }
  n=0
  while read -r pid; do
    [ -n "$pid" ] || continue
    if kill -0 "$pid" 2>/dev/null; then kill -TERM "$pid" && n=$((n + 1)) && stopped="$stopped $pid"; fi
  done < "$f"
  rm -f "$f"
  echo "kill-team.sh: stopped $n processes (players and coach) of $team" >&2
done
# (A zombie counts as running until its parent reaps it: at worst the wait runs its 5 s.)
for _ in $(seq 50); do
  left=
  for pid in $stopped; do kill -0 "$pid" 2>/dev/null && left="$left $pid"; done
  stopped=$left
  [ -z "$stopped" ] && exit 0
  sleep 0.1
done
for pid in $stopped; do
  kill -KILL "$pid" 2>/dev/null && echo "kill-team.sh: $pid did not end within 5 s: killed" >&2
done
exit 0
