#!/usr/bin/env bash
# Wall time of whole matches on unison-server in synch mode (the issues' match benchmarks):
#   1. 22 minimal scripted clients over UDP, 6000 cycles (goal <= 10 s on 2 cores),
#   2. Unison vs Solo, 6000 cycles, decision logs on (goal <= 25 s on 2 cores).
# Builds what is missing first. The figures depend on the machine's load: run it on a quiet one.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" >/dev/null
echo "== 22 scripted clients, full match"
"$root/build/tests/server_match_integration_test" --gtest_filter='*FullSynchMatch*' | grep '\[ full match \]'
echo "== Unison vs Solo, full match"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# CPU time of the whole match (server, 22 players, coaches; every descendant) with perf stat when
# it is there: unlike the wall time, it barely depends on what else the machine runs.
pre=()
command -v perf > /dev/null && pre=(perf stat -x, -e task-clock,context-switches -o "$out/perf.csv" --)
"${pre[@]+"${pre[@]}"}" "$root/scripts/match.sh" --bin "$root/build/bin" --no-stats --port 6700 --out "$out" >/dev/null 2>&1
grep -h 'match over' "$out"/001/server.log
if [ -s "$out/perf.csv" ]; then
  awk -F, '/task-clock/ {printf "CPU %.1f s (user+sys, all processes)", $1 / 1000} /context-switches/ {printf ", %d context switches\n", $1}' "$out/perf.csv"
fi
