#!/usr/bin/env bash
# Builds and runs every Google Benchmark binary (build/bench/*) and prints its figures.
# Extra args go to each benchmark (e.g. --benchmark_filter=see).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
for b in "$root"/build/bench/*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" --benchmark_min_time=0.2 "$@"
done
