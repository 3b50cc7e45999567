#!/bin/sh
# Starts one Unison team: the goalie first, then the field players, then the online coach (like
# helios-base's start.sh); usable as rcssserver's team_l_start / team_r_start, which run it with
# /bin/sh -c.
#   scripts/start-team.sh -h HOST -p PORT -t TEAM [-n N] [-P COACH_PORT] [--no-coach] [player options ...]
# -n N starts N players (goalie included, default 11). -P sets the online coach port (default
# PORT+2, i.e. 6002); --no-coach (also -C / --without-coach, anywhere on the line) starts no
# coach. Every other option is passed to each unison-player (e.g. --strategy solo --log-dir
# logs/run1 --version 19); the coach gets --log-dir and --version from them.
# The child PIDs are recorded in $UNISON_PID_DIR (default logs/pids)/<TEAM>.pids for
# scripts/kill-team.sh. The binaries are $UNISON_PLAYER / $UNISON_COACH, else
# build/bin/unison-player and build/bin/unison-coach (without a coach binary the team plays
# without a coach, and says so).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
host=127.0.0.1
port=6000
coach_port=
team=Unison
n=11
with_coach=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--host) host=$2; shift 2 ;;
    -p|--port) port=$2; shift 2 ;;
    -P|--coach-port) coach_port=$2; shift 2 ;;
    -t|--team|--teamname) team=$2; shift 2 ;;
    -n|--number) n=$2; shift 2 ;;
    -C|--no-coach|--without-coach) with_coach=0; shift ;;
    *) break ;;
  esac
done
[ -n "$coach_port" ] || coach_port=$((port + 2))
# The remaining arguments go to the players, minus --no-coach; --log-dir and --version are noted
# for the coach. (Rotating through "$@" keeps arguments with spaces intact.)
coach_log_dir=
coach_version=
expect=
count=$#
k=0
while [ "$k" -lt "$count" ]; do
  a=$1
  shift
  k=$((k + 1))
  case "$expect" in
    log-dir) coach_log_dir=$a ;;
    version) coach_version=$a ;;
  esac
  expect=
  case "$a" in
    -C|--no-coach|--without-coach) with_coach=0; continue ;;
    --log-dir) expect=log-dir ;;
    --log-dir=*) coach_log_dir=${a#--log-dir=} ;;
    --version) expect=version ;;
    --version=*) coach_version=${a#--version=} ;;
  esac
  set -- "$@" "$a"
done
player=${UNISON_PLAYER:-$here/build/bin/unison-player}
coach=${UNISON_COACH:-$here/build/bin/unison-coach}
if [ ! -x "$player" ]; then
  echo "start-team.sh: no player binary at $player (build it, or set UNISON_PLAYER)" >&2
  exit 1
fi
piddir=${UNISON_PID_DIR:-$here/logs/pids}
mkdir -p "$piddir"
pidfile=$piddir/$team.pids
: > "$pidfile"
pids=
i=1
while [ "$i" -le "$n" ]; do
  if [ "$i" -eq 1 ]; then
    # The goalie must get unum 1: the field players start once the server has accepted it
    # (it creates the ready file then), or after 10 s.
    ready=$piddir/$team.goalie-ready
    rm -f "$ready"
    "$player" -h "$host" -p "$port" -t "$team" -g --formations "$here/formations" --ready-file "$ready" "$@" &
    goalie=$!
    echo $goalie >> "$pidfile"
    pids=$goalie
    for _ in $(seq 200); do
      [ -e "$ready" ] && break
      kill -0 "$goalie" 2>/dev/null || break
      sleep 0.05
    done
    rm -f "$ready"
  else
    "$player" -h "$host" -p "$port" -t "$team" --formations "$here/formations" "$@" &
    echo $! >> "$pidfile"
    pids="$pids $!"
    # Uniform numbers follow the order of the inits: give each a moment to be answered.
    sleep 0.05
  fi
  i=$((i + 1))
done
started="$n players"
if [ "$with_coach" -eq 1 ]; then
  if [ -x "$coach" ]; then
    # rcssserver refuses a coach before the team has a player (it retries on no_such_team).
    sleep 0.2
    (
      set --
      [ -z "$coach_log_dir" ] || set -- "$@" --log-dir "$coach_log_dir"
      [ -z "$coach_version" ] || set -- "$@" --version "$coach_version"
      exec "$coach" -h "$host" -p "$coach_port" -t "$team" --formations "$here/formations" "$@"
    ) &
    echo $! >> "$pidfile"
    pids="$pids $!"
    started="$started and the coach"
  else
    echo "start-team.sh: no coach binary at $coach (build it, or set UNISON_COACH): $team plays without a coach" >&2
  fi
fi
echo "start-team.sh: started $started of $team (pids in $pidfile)" >&2
# SIGINT/SIGTERM (a server's end signals the team's process group, kill-team.sh these PIDs): pass
# it on and wait for the players and the coach to close their logs, so that this script ends
# after them (a server that waits for it knows the team is done) and reaps them.
trap 'trap - INT TERM; kill -TERM $pids 2>/dev/null || true; wait; exit 0' INT TERM
wait
