#!/usr/bin/env bash
# Plays matches (one full 11v11 match Unison vs Solo on the bundled unison-server in synch mode by
# default) and prints their statistics. Builds whatever is missing first.
#   scripts/match.sh [--games N] [-j J] [--seed S] [--port P] [--out DIR] [--realtime]
#                    [--left CMD] [--right CMD] [--left-name T] [--right-name T]
#                    [--left-opts "PLAYER OPTS"] [--right-opts "PLAYER OPTS"]
#                    [--server PATH] [--isolate | --no-isolate] [--bin DIR] [--no-gzip] [--no-stats]
#                    [--emit-jobs FILE] [server::x=y | player::x=y | mini::x=y ...]
#  --games N      play N games (default 1); game g (1..N) uses seed S+g-1 (default S = 1)
#  -j J           J games at once, each on its own ports (P + 10 * slot; default P = 6000)
#  --left/--right a team start command called rcssserver-style as `CMD -h HOST -p PORT -t TEAM`
#                 (default scripts/start-team.sh; Unison's players then also get --log-dir GAME_DIR
#                 and write their decision logs there). Team names: --left-name (Unison), --right-name (Solo)
#  --left-opts / --right-opts  appended to that side's command (our own right team also gets
#                 --strategy solo, unless --right-opts-raw; a --right CMD team gets only what is given)
#  --server PATH  a real rcssserver instead of build/bin/unison-server (mini:: options are refused).
#                 rcssserver binds every interface, so it runs in its own network namespace
#                 (unshare --net --map-root-user) unless --no-isolate; --isolate does it for ours too
#  --bin DIR      take unison-server/-player/-logstats/-passstats/-runsummary from DIR, skip the build
#  --no-batch     start the teams as normal tasks (default in synch mode: SCHED_BATCH via chrt, so
#                 that a woken player does not preempt the server's round of sends; timing only)
#  --no-gzip      keep the decision logs as .jsonl (default: gzip -1 after the game, ~4x smaller)
#  --emit-jobs F  do not play: write one self-contained command line per game to F (GNU parallel,
#                 Slurm arrays); unison-passstats / unison-runsummary then read the union of folders
# Each game leaves logs/<run>/<NNN>/ with rcg, rcl, decision logs, server.log and summary.json; the
# run ends with a results table, W/D/L and mean goals with 95% CI (logs/<run>/summary.json).
# Teams this script started are killed at the end and on Ctrl-C: the server runs in its own process
# group (setsid), which is signalled as a group, and the players by the PIDs start-team.sh recorded.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
self="$root/scripts/match.sh"

games=1
jobs=1
seed=1
port=6000
out=""
synch=true
left_cmd=""
right_cmd=""
left_name=Unison
right_name=Solo
left_opts=""
right_opts=""
right_raw=""
server=""
isolate=auto
bin=""
gzip_logs=true
stats=true
batch=true
emit=""
one=""
server_opts=()

usage() { sed -n '2,27p' "$self" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --games) games=$2; shift 2 ;;
    -j|--jobs) jobs=$2; shift 2 ;;
    -j*) jobs=${1#-j}; shift ;;
    --seed) seed=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --realtime) synch=false; shift ;;
    --left) left_cmd=$2; shift 2 ;;
    --right) right_cmd=$2; shift 2 ;;
    --left-name) left_name=$2; shift 2 ;;
    --right-name) right_name=$2; shift 2 ;;
    --left-opts) left_opts=$2; shift 2 ;;
    --right-opts) right_opts=$2; shift 2 ;;
    --right-opts-raw) right_opts=$2; right_raw=yes; shift 2 ;;
    --server) server=$2; shift 2 ;;
    --isolate) isolate=yes; shift ;;
    --no-isolate) isolate=no; shift ;;
    --bin) bin=$2; shift 2 ;;
    --no-gzip) gzip_logs=false; shift ;;
    --no-stats) stats=false; shift ;;
    --no-batch) batch=false; shift ;;
    --emit-jobs) emit=$2; shift 2 ;;
    --one) one=$2; shift 2 ;;  # internal: play exactly one game into this folder
    server::*|player::*|mini::*) server_opts+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "match.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
for v in games jobs seed port; do
  case "${!v}" in ''|*[!0-9-]*) echo "match.sh: --$v needs an integer, got '${!v}'" >&2; exit 2 ;; esac
done
[ "$games" -ge 1 ] && [ "$jobs" -ge 1 ] || { echo "match.sh: --games and -j must be >= 1" >&2; exit 2; }
# Our own right team is Solo (the uncoordinated strategy); another team's command gets only its options.
if [ -z "$right_cmd" ] && [ -z "$right_raw" ]; then right_opts="--strategy solo${right_opts:+ $right_opts}"; fi
if [ -n "$server" ]; then
  for o in "${server_opts[@]+"${server_opts[@]}"}"; do
    case "$o" in mini::*) echo "match.sh: $o is an option of unison-server only, not of $server" >&2; exit 2 ;; esac
  done
  [ -x "$server" ] || { echo "match.sh: --server $server is not an executable" >&2; exit 2; }
  case "$server" in /*) ;; *) server="$(cd "$(dirname "$server")" && pwd)/$(basename "$server")" ;; esac
fi
[ "$isolate" = auto ] && { [ -n "$server" ] && isolate=yes || isolate=no; }

if [ -z "$bin" ]; then
  bin="$root/build/bin"
  if [ -z "$one" ] && [ -z "$emit" ]; then "$root/scripts/build.sh" >/dev/null; fi
fi
bin="$(cd "$bin" && pwd)"
need=(unison-player)
[ -z "$server" ] && need+=(unison-server)
for b in "${need[@]}"; do
  [ -x "$bin/$b" ] || { echo "match.sh: $bin/$b was not built" >&2; exit 2; }
done

# The options that every game of the run shares (for the --one children and --emit-jobs lines).
common=(--bin "$bin" --left-name "$left_name" --right-name "$right_name" --left-opts "$left_opts"
        --right-opts-raw "$right_opts")
[ -n "$left_cmd" ] && common+=(--left "$left_cmd")
[ -n "$right_cmd" ] && common+=(--right "$right_cmd")
[ -n "$server" ] && common+=(--server "$server")
[ "$isolate" = yes ] && common+=(--isolate) || common+=(--no-isolate)
[ "$synch" = false ] && common+=(--realtime)
[ "$gzip_logs" = false ] && common+=(--no-gzip)
[ "$batch" = false ] && common+=(--no-batch)
common+=("${server_opts[@]+"${server_opts[@]}"}")

json_str() {  # a JSON string literal of $1
  local s=$1
  s=${s//\\/\\\\}; s=${s//\"/\\\"}; s=${s//$'\t'/\\t}; s=${s//$'\n'/\\n}; s=${s//$'\r'/\\r}
  printf '"%s"' "$s"
}
now() { date +%s.%N; }

# ------------------------------------------------------------------ one game (--one DIR)
play_one() {
  local dir=$1
  mkdir -p "$dir"
  dir="$(cd "$dir" && pwd)"
  rm -f "$dir"/*.rcg "$dir"/*.rcl "$dir"/*.rcg.gz "$dir"/*.rcl.gz "$dir"/*.jsonl "$dir"/*.jsonl.gz "$dir/summary.json"
  export UNISON_PID_DIR="$dir/pids" UNISON_PLAYER="$bin/unison-player"
  [ -x "$bin/unison-coach" ] && export UNISON_COACH="$bin/unison-coach"
  local host=127.0.0.1
  local lc rc
  if [ -n "$left_cmd" ]; then lc="$left_cmd -h $host -p $port -t $left_name $left_opts"
  else lc="$root/scripts/start-team.sh -h $host -p $port -t $left_name --log-dir $dir $left_opts"; fi
  if [ -n "$right_cmd" ]; then rc="$right_cmd -h $host -p $port -t $right_name $right_opts"
  else rc="$root/scripts/start-team.sh -h $host -p $port -t $right_name --log-dir $dir $right_opts"; fi
  if [ "$synch" = true ] && [ "$batch" = true ] && command -v chrt > /dev/null; then
    # SCHED_BATCH players (sched(7)): a woken batch task does not preempt the running one. In a
    # synch match every player is woken each cycle by the server's sensor bursts; as normal
    # tasks they preempted the server in the middle of its round of sends (and each other) on
    # a 2-core machine. Measured: ~20% less CPU per match (537k instead of 836k context
    # switches). Timing only: what the players receive and decide is unchanged.
    lc="chrt --batch 0 $lc"
    rc="chrt --batch 0 $rc"
  fi
  local cmd=("${server:-$bin/unison-server}"
    server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2))
    server::synch_mode="$synch" server::auto_mode=true
    server::nr_extra_halfs=0 server::penalty_shoot_outs=false
    server::game_log_dir="$dir" server::text_log_dir="$dir")
  if [ -z "$server" ]; then
    cmd+=(server::team_l_start="$lc" server::team_r_start="$rc" mini::seed="$seed")
  else
    # rcssserver joins its arguments into one string and quotes an argument with spaces as a whole,
    # which its parser then rejects: the value goes quoted in the argument after "name=".
    cmd+=(server::team_l_start= "'$lc'" server::team_r_start= "'$rc'")
  fi
  cmd+=("${server_opts[@]+"${server_opts[@]}"}")
  local run_cmd=("${cmd[@]}")
  if [ "$isolate" = yes ]; then
    # Own network namespace: only this game's clients reach the server, whatever it binds.
    run_cmd=(unshare --net --map-root-user --pid --fork --kill-child
             sh -c 'ip link set lo up && exec "$@"' isolate "${cmd[@]}")
  fi
  if [ -n "$server" ] && [ -z "${USER:-}${USERNAME:-}${RCSS_CONF_DIR:-}" ]; then
    # rcssserver expands ~/.rcssserver through $USER; without it, it writes its config files into
    # a folder literally named '~' in the working directory. RCSS_CONF_DIR points it into the game.
    run_cmd=(env RCSS_CONF_DIR="$dir/rcssserver-conf" "${run_cmd[@]}")
  fi
  local begin end spid status=0
  begin=$(now)
  # setsid: the server leads its own process group; its team commands inherit it (rcssserver) or get
  # their own (unison-server kills those itself). Signalling -PGID ends all of them, nothing else.
  # env --default-signal: a background job of a script starts with SIGINT ignored, which the server
  # and its players would inherit through exec (they stop on SIGINT/SIGTERM): give them the default.
  setsid env --default-signal=INT,TERM "${run_cmd[@]}" > "$dir/server.log" 2>&1 &
  spid=$!
  echo "$spid" > "$dir/server.pid"
  stop_game() {
    kill -TERM -- "-$spid" 2>/dev/null || true
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$spid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL -- "-$spid" 2>/dev/null || true
    UNISON_PID_DIR="$dir/pids" "$root/scripts/kill-team.sh" >/dev/null 2>&1 || true
    rm -f "$dir/server.pid"
  }
  trap 'stop_game; exit 130' INT TERM
  wait "$spid" || status=$?
  trap - INT TERM
  end=$(now)
  # Whatever is left of the teams (all of them after rcssserver, which signals them but does not
  # wait; a player that ignored the server's end) gets SIGTERM and up to 5 s to close its logs
  # before they are compressed, then SIGKILL: by PID (kill-team.sh) and the server's group.
  kill -TERM -- "-$spid" 2>/dev/null || true
  UNISON_PID_DIR="$dir/pids" "$root/scripts/kill-team.sh" >/dev/null 2>&1 || true
  for _ in $(seq 50); do
    kill -0 -- "-$spid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL -- "-$spid" 2>/dev/null || true
  local rcg rcl ok=true err="" teams="" score_l=0 score_r=0 cycles=0 left="" right=""
  rcg=$(ls -t "$dir"/*.rcg "$dir"/*.rcg.gz 2>/dev/null | grep -v '/incomplete\.' | head -n 1 || true)
  rcl=$(ls -t "$dir"/*.rcl "$dir"/*.rcl.gz 2>/dev/null | grep -v '/incomplete\.' | head -n 1 || true)
  if [ -z "$rcg" ]; then
    ok=false; err="no game log written (server exit $status, see server.log)"
  else
    teams=$(zcat -f "$rcg" | grep '^(team ' | tail -n 1 | tr -d '()' || true)
    cycles=$(zcat -f "$rcg" | grep -o '^(show [0-9]*' | tail -n 1 | awk '{print $2}' || true)
    read -r _ _ left right score_l score_r _ <<< "$teams" || true
    [ -n "$left" ] || { ok=false; err="no (team ...) record in $rcg"; }
    [ "$status" -eq 0 ] || err="server exit status $status"
  fi
  if [ "$gzip_logs" = true ]; then
    for f in "$dir"/*.jsonl; do [ -f "$f" ] && gzip -1 -f "$f"; done
  fi
  {
    printf '{"kind": "game", "dir": %s, "ok": %s' "$(json_str "$dir")" "$ok"
    [ -n "$err" ] && printf ', "error": %s' "$(json_str "$err")"
    if [ "$ok" = true ]; then
      printf ', "teams": [%s, %s], "score": [%d, %d], "cycles": %d' "$(json_str "$left")" "$(json_str "$right")" \
        "$score_l" "$score_r" "${cycles:-0}"
    fi
    printf ', "wall_s": %s, "seed": %d, "port": %d' "$(awk -v a="$begin" -v b="$end" 'BEGIN{printf "%.3f", b-a}')" "$seed" "$port"
    printf ', "rcg": %s, "rcl": %s' "$(json_str "${rcg:-}")" "$(json_str "${rcl:-}")"
    printf ', "left_command": %s, "right_command": %s' "$(json_str "$lc")" "$(json_str "$rc")"
    printf ', "server_command": ['
    local first=true a
    for a in "${cmd[@]}"; do $first || printf ', '; first=false; json_str "$a"; done
    printf '], "isolated": %s}\n' "$([ "$isolate" = yes ] && echo true || echo false)"
  } > "$dir/summary.json"
  rm -f "$dir/server.pid"
  [ "$ok" = true ]
}

if [ -n "$one" ]; then
  play_one "$one"
  exit $?
fi

run="${out:-$root/logs/$(date +%Y%m%d-%H%M%S)}"
mkdir -p "$run"
run="$(cd "$run" && pwd)"
gamedir() { printf '%s/%03d' "$run" "$1"; }

# ------------------------------------------------------------------ --emit-jobs
if [ -n "$emit" ]; then
  : > "$emit"
  for g in $(seq 1 "$games"); do
    # Distinct ports also when a machine runs several of these lines at once.
    p=$((port + 10 * ((g - 1) % 500)))
    line=$(printf '%q ' "$self" --one "$(gamedir "$g")" --seed $((seed + g - 1)) --port "$p" "${common[@]}")
    echo "$line" >> "$emit"
  done
  echo "match.sh: wrote $games job line(s) to $emit (results in $run/NNN/)" >&2
  echo "  GNU parallel: parallel -j2 --sshlogin host1,host2 < $emit   (same checkout path on every host)" >&2
  echo "  Slurm array:  sbatch --array=1-$games --wrap 'sed -n \"\${SLURM_ARRAY_TASK_ID}p\" $emit | bash'" >&2
  echo "  then:         $bin/unison-runsummary $run ... ; $bin/unison-passstats $run ..." >&2
  exit 0
fi

# ------------------------------------------------------------------ the run
desc="$left_name vs $right_name"
[ -n "$server" ] && desc="$desc on $server"
echo "match.sh: $desc, $games game(s), $jobs at a time, seeds $seed..$((seed + games - 1)), logs in $run" >&2
half_s=300
for o in "${server_opts[@]+"${server_opts[@]}"}"; do case "$o" in server::half_time=*) half_s=${o#*=} ;; esac; done
expect_cycles=$((half_s * 10 * 2))

declare -A pid_slot=() pid_game=()
free_slots=()
for s in $(seq 0 $((jobs - 1))); do free_slots+=("$s"); done
next=1 done_games=0 failed=0 done_cycles=0
t0=$(now)
cleanup() {
  trap - INT TERM
  echo >&2
  echo "match.sh: interrupted, stopping the running games" >&2
  for p in "${!pid_slot[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${!pid_slot[@]}"; do wait "$p" 2>/dev/null || true; done
  exit 130
}
trap cleanup INT TERM

running_cycles() {  # cycles reached by the games still running (their incomplete.rcg)
  local sum=0 g c
  for p in "${!pid_game[@]}"; do
    g=$(gamedir "${pid_game[$p]}")
    c=$(tail -c 4000 "$g/incomplete.rcg" 2>/dev/null | grep -o '^(show [0-9]*' | tail -n 1 | awk '{print $2}' || true)
    sum=$((sum + ${c:-0}))
  done
  echo "$sum"
}
progress() {
  # Only when it is shown: its tail/grep/awk pipelines, once a second, cost ~5% of a 2-core
  # machine during a match (forks are expensive on a VM), which the players then lack.
  [ -t 2 ] || [ "${1:-}" = force ] || return 0
  local el rc_now total rate eta
  el=$(awk -v a="$t0" -v b="$(now)" 'BEGIN{printf "%.1f", b-a}')
  rc_now=$(running_cycles)
  total=$((done_cycles + rc_now))
  rate=$(awk -v c="$total" -v e="$el" 'BEGIN{ if (e > 0) printf "%.0f", c/e; else print 0 }')
  eta=$(awk -v c="$total" -v r="$rate" -v n="$games" -v x="$expect_cycles" \
    'BEGIN{ left = n*x - c; if (r > 0 && left > 0) printf "%ds", left/r; else print "-" }')
  local line
  line=$(printf 'match.sh: %d/%d games done (%d failed), %d running, %s cycles/s, %ss elapsed, ETA %s' \
    "$done_games" "$games" "$failed" "${#pid_slot[@]}" "$rate" "$el" "$eta")
  if [ -t 2 ]; then printf '\r%s\033[K' "$line" >&2; else [ "${1:-}" = force ] && echo "$line" >&2; fi
  return 0
}

while :; do
  while [ "${#pid_slot[@]}" -lt "$jobs" ] && [ "$next" -le "$games" ]; do
    slot=${free_slots[0]}
    free_slots=("${free_slots[@]:1}")
    mkdir -p "$(gamedir "$next")"
    "$self" --one "$(gamedir "$next")" --seed $((seed + next - 1)) --port $((port + 10 * slot)) "${common[@]}" \
      > "$(gamedir "$next")/match.out" 2>&1 &
    pid_slot[$!]=$slot
    pid_game[$!]=$next
    next=$((next + 1))
  done
  [ "${#pid_slot[@]}" -eq 0 ] && break
  sleep 1
  for p in "${!pid_slot[@]}"; do
    kill -0 "$p" 2>/dev/null && continue
    st=0; wait "$p" || st=$?
    g=${pid_game[$p]}
    free_slots+=("${pid_slot[$p]}")
    unset "pid_slot[$p]" "pid_game[$p]"
    done_games=$((done_games + 1))
    [ "$st" -eq 0 ] || failed=$((failed + 1))
    c=$(grep -o '"cycles": [0-9]*' "$(gamedir "$g")/summary.json" 2>/dev/null | awk '{print $2}' || true)
    done_cycles=$((done_cycles + ${c:-0}))
    [ "$st" -eq 0 ] || { echo >&2; echo "match.sh: game $g failed, see $(gamedir "$g")/server.log" >&2; }
    progress force
  done
  progress
done
trap - INT TERM
[ -t 2 ] && echo >&2
t1=$(now)
echo "match.sh: $games game(s) in $(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b-a}') s wall, logs in $run" >&2

"$bin/unison-runsummary" "$run" --write "$run/summary.json" || true
if [ "$games" -eq 1 ] && [ -x "$bin/unison-logstats" ]; then
  g=$(gamedir 1)
  rcg=$(ls "$g"/*.rcg "$g"/*.rcg.gz 2>/dev/null | grep -v '/incomplete\.' | head -n 1 || true)
  rcl=$(ls "$g"/*.rcl "$g"/*.rcl.gz 2>/dev/null | grep -v '/incomplete\.' | head -n 1 || true)
  [ -n "$rcg" ] && { echo; "$bin/unison-logstats" "$rcg" ${rcl:+"$rcl"} || true; }
fi
if [ "$stats" = true ] && [ -x "$bin/unison-passstats" ]; then
  echo
  "$bin/unison-passstats" -q "$run" || true
fi
[ "$failed" -eq 0 ]
