#!/bin/sh
# Starts one Unison team: the goalie first, then the field players (usable as rcssserver's
# team_l_start / team_r_start, which run it with /bin/sh -c).
#   scripts/start-team.sh -h HOST -p PORT -t TEAM [-n N] [player options ...]
# -n N starts N players (goalie included, default 11). Every other option is passed to each
# unison-player (e.g. --strategy solo --log-dir logs/run1 --version 19).
# The child PIDs are recorded in $UNISON_PID_DIR (default logs/pids)/<TEAM>.pids for
# scripts/kill-team.sh. The player binary is $UNISON_PLAYER, else build/bin/unison-player.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
host=127.0.0.1
port=6000
team=Unison
n=11
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--host) host=$2; shift 2 ;;
    -p|--port) port=$2; shift 2 ;;
    -t|--team|--teamname) team=$2; shift 2 ;;
    -n|--number) n=$2; shift 2 ;;
    *) break ;;
  esac
done
player=${UNISON_PLAYER:-$here/build/bin/unison-player}
if [ ! -x "$player" ]; then
  echo "start-team.sh: no player binary at $player (build it, or set UNISON_PLAYER)" >&2
  exit 1
fi
piddir=${UNISON_PID_DIR:-$here/logs/pids}
mkdir -p "$piddir"
pidfile=$piddir/$team.pids
: > "$pidfile"
i=1
while [ "$i" -le "$n" ]; do
  if [ "$i" -eq 1 ]; then
    "$player" -h "$host" -p "$port" -t "$team" -g --formations "$here/formations" "$@" &
  else
    "$player" -h "$host" -p "$port" -t "$team" --formations "$here/formations" "$@" &
  fi
  echo $! >> "$pidfile"
  # The goalie must get unum 1: give each init a moment to be answered before the next.
  sleep 0.05
  i=$((i + 1))
done
echo "start-team.sh: started $n players of $team (pids in $pidfile)" >&2
wait
