#!/usr/bin/env bash
# The paper's communication experiment (Buck et al., table of section 4.1) in one command: Unison
# vs Solo on unison-server under five conditions, N games each with the same seeds, then the table
# in the paper's form (pass-match %, goals per game) beside the paper's figures, the go2ball table,
# Markdown + CSV files and an SVG plot in the run folder.
#   scripts/experiment-comm.sh [--games N] [-j J] [--seed S] [--out DIR] [--bin DIR]
#                              [--team-opts "PLAYER OPTS"] [--only COND,...] [match.sh options ...]
# Conditions (names used for the sub-folders):
#   full   full communication
#   bd120  a communication breakdown every 120 s lasting U[0,30] s (mini::comm_breakdown_every=120
#          mini::comm_breakdown_max=30: nobody hears a teammate during it)
#   bd60   every 60 s, U[0,30] s
#   bd30   every 30 s, U[0,30] s
#   none   no communication (Unison's players with --comm=off)
# --team-opts go to Unison's players in every condition (default: --strategy paper when the player
# offers it). Other options (server::..., --port, --realtime, ...) go to scripts/match.sh as they are.
# The tables can be remade from the folders later: python3 scripts/comm_table.py DIR.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
games=10
jobs=1
seed=1
out=""
bin=""
team_opts=__auto__
only="full,bd120,bd60,bd30,none"
pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --games) games=$2; shift 2 ;;
    -j|--jobs) jobs=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --team-opts) team_opts=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) pass+=("$1"); shift ;;
  esac
done
if [ -z "$bin" ]; then
  "$root/scripts/build.sh" >/dev/null
  bin="$root/build/bin"
fi
bin="$(cd "$bin" && pwd)"
if [ "$team_opts" = __auto__ ]; then
  if "$bin/unison-player" --help 2>&1 | grep -q 'paper'; then team_opts="--strategy paper"
  else
    team_opts=""
    echo "experiment-comm.sh: this unison-player has no --strategy paper; Unison plays its default strategy" >&2
  fi
fi
run="${out:-$root/logs/comm-$(date +%Y%m%d-%H%M%S)}"
mkdir -p "$run"
run="$(cd "$run" && pwd)"
begin=$(date +%s)
IFS=, read -r -a conds <<< "$only"
for c in "${conds[@]}"; do
  case "$c" in
    full) opts=() ; lopts="" ;;
    bd120) opts=(mini::comm_breakdown_every=120 mini::comm_breakdown_max=30); lopts="" ;;
    bd60) opts=(mini::comm_breakdown_every=60 mini::comm_breakdown_max=30); lopts="" ;;
    bd30) opts=(mini::comm_breakdown_every=30 mini::comm_breakdown_max=30); lopts="" ;;
    none) opts=(); lopts="--comm=off" ;;
    *) echo "experiment-comm.sh: unknown condition '$c'" >&2; exit 2 ;;
  esac
  echo "experiment-comm.sh: condition $c: $games game(s)" >&2
  "$root/scripts/match.sh" --bin "$bin" --games "$games" -j "$jobs" --seed "$seed" --out "$run/$c" --no-stats \
    --left-opts "$team_opts $lopts" "${opts[@]+"${opts[@]}"}" "${pass[@]+"${pass[@]}"}" > "$run/$c.log" 2>&1 || \
    echo "experiment-comm.sh: some games of $c failed (see $run/$c.log)" >&2
  "$bin/unison-passstats" -q --json "$run/$c" > "$run/$c/passstats.json" 2> "$run/$c/passstats.err" || true
done
end=$(date +%s)
echo "experiment-comm.sh: $(( ${#conds[@]} * games )) games in $((end - begin)) s wall" >&2
echo "$((end - begin))" > "$run/wall_seconds"
python3 "$root/scripts/comm_table.py" "$run"
