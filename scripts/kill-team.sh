#!/bin/sh
# Stops the players and the coach that scripts/start-team.sh recorded, and only those.
#   scripts/kill-team.sh [TEAM ...]     (default: every team recorded in the pid folder)
# Each process gets SIGTERM (players and coach say (bye) and exit); PIDs that are gone are skipped.
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
piddir=${UNISON_PID_DIR:-$here/logs/pids}
if [ $# -eq 0 ]; then
  set -- $(ls "$piddir" 2>/dev/null | sed -n 's/\.pids$//p')
fi
for team in "$@"; do
  f=$piddir/$team.pids
  [ -f "$f" ] || { echo "kill-team.sh: no pid file for $team" >&2; continue; }
  n=0
  while read -r pid; do
    [ -n "$pid" ] || continue
    if kill -0 "$pid" 2>/dev/null; then kill -TERM "$pid" && n=$((n + 1)); fi
  done < "$f"
  rm -f "$f"
  echo "kill-team.sh: stopped $n processes (players and coach) of $team" >&2
done
