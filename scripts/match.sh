#!/usr/bin/env bash
# Plays one full 11v11 match (Unison vs Solo by default) on the bundled unison-server in synch
# mode and prints its statistics. Builds whatever is missing first.
#   scripts/match.sh [--seed S] [--port P] [--out DIR] [--realtime]
#                    [--left-opts "PLAYER OPTS"] [--right-opts "PLAYER OPTS"] [server::x=y | mini::x=y ...]
# The run folder (default logs/<date>-<time>/) receives the rcg, rcl and the players' decision logs.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seed=1
port=6000
out=""
synch=true
left_opts=""
right_opts="--strategy solo"
server_opts=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seed) seed=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --realtime) synch=false; shift ;;
    --left-opts) left_opts=$2; shift 2 ;;
    --right-opts) right_opts="--strategy solo $2"; shift 2 ;;
    server::*|player::*|mini::*) server_opts+=("$1"); shift ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "match.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

"$root/scripts/build.sh" >/dev/null
for bin in unison-server unison-player; do
  if [ ! -x "$root/build/bin/$bin" ]; then
    echo "match.sh: build/bin/$bin was not built" >&2
    exit 2
  fi
done

run="${out:-$root/logs/$(date +%Y%m%d-%H%M%S)}"
mkdir -p "$run"
run="$(cd "$run" && pwd)"
export UNISON_PID_DIR="$run/pids"
start="$root/scripts/start-team.sh -h 127.0.0.1 -p $port"
echo "match.sh: Unison vs Solo, seed $seed, logs in $run" >&2
begin=$(date +%s.%N)
"$root/build/bin/unison-server" \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::synch_mode="$synch" server::auto_mode=true \
  server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
  server::game_log_dir="$run" server::text_log_dir="$run" \
  server::team_l_start="$start -t Unison --log-dir $run $left_opts" \
  server::team_r_start="$start -t Solo --log-dir $run $right_opts" \
  mini::seed="$seed" "${server_opts[@]}" > "$run/server.log" 2>&1 || {
    echo "match.sh: unison-server failed, see $run/server.log" >&2
    tail -n 20 "$run/server.log" >&2
    exit 1
  }
end=$(date +%s.%N)
rcg=$(ls -t "$run"/*.rcg* 2>/dev/null | head -n 1)
[ -n "$rcg" ] || { echo "match.sh: no game log written in $run" >&2; exit 1; }
rcl=$(ls -t "$run"/*.rcl* 2>/dev/null | head -n 1)
awk -v f="$rcg" -v a="$begin" -v b="$end" 'BEGIN { printf "match.sh: game log %s (%.1f s wall)\n", f, b - a }'
if [ -x "$root/build/bin/unison-logstats" ]; then
  "$root/build/bin/unison-logstats" "$rcg" ${rcl:+"$rcl"}
else
  # Without the statistics tool: the score is the last (team ...) record of the game log.
  zcat -f "$rcg" | grep '^(team ' | tail -n 1 | tr -d '()' | awk '{print "score: " $3 " " $5 " - " $6 " " $4}'
fi
