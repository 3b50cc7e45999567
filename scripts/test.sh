#!/usr/bin/env bash
# Installs what is missing, builds into build/, and runs every test:
#   1. the full test suite (unit + golden + integration) on the optimized build,
#   2. the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/),
#   3. each libFuzzer target for UNISON_FUZZ_SECONDS (default 60) s (build-fuzz/, clang).
# It ends with one line per skipped test and why (scripts/test_summary.py), then
# "tests: N passed, N failed, N skipped" over steps 1 and 2.
# The tests against the real systems run when these name them (skipped, saying so, otherwise):
#   RCSSSERVER=/path/to/rcssserver  HELIOS_BASE_DIR=/path/to/helios-base (or its src/), with
#   LD_LIBRARY_PATH reaching librcsc's lib/ (README.md, "Testing against the real systems").
# Options: --fast  only step 1.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fast=0
[ "${1:-}" = "--fast" ] && fast=1
jobs="${UNISON_JOBS:-$(nproc)}"
"$root/scripts/setup.sh"
# A full disk fails a build midway with "No space left on device": say up front what there is.
echo "== disk: $(df -Ph "$root" | awk 'NR == 2 {print $4}') free for build/, build-asan/ and build-fuzz/"

echo "== build (build/)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$root/build" -j "$jobs"
reports=()
# Runs ctest with a JUnit report for the summary; a failure still prints the summary, then stops.
run_ctest() {
  local dir="$1"
  shift
  local report="$dir/Testing/$(basename "$dir").xml" status=0
  rm -f "$report"
  # Whole outputs in the report (ctest keeps 1 KB of a passed test's): its skipped cases are listed.
  ctest --test-dir "$dir" --output-on-failure --test-output-size-passed 4000000 --output-junit "$report" "$@" || status=$?
  reports+=("$report")
  if [ $status -ne 0 ]; then
    python3 "$root/scripts/test_summary.py" "${reports[@]}"
    exit $status
  fi
}
echo "== tests"
run_ctest "$root/build" -j "$jobs"
if [ $fast -eq 1 ]; then
  python3 "$root/scripts/test_summary.py" "${reports[@]}"
  exit 0
fi

echo "== unit tests under ASan + UBSan (build-asan/)"
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Debug -DUNISON_SANITIZE=ON -DUNISON_BENCH=OFF >/dev/null
cmake --build "$root/build-asan" -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_ctest "$root/build-asan" -j "$jobs" -L unit

echo "== fuzzing (build-fuzz/, ${UNISON_FUZZ_SECONDS:-60} s per target)"
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DUNISON_FUZZ=ON -DUNISON_TESTS=OFF -DUNISON_BENCH=OFF >/dev/null
cmake --build "$root/build-fuzz" -j "$jobs" --target fuzzers
shopt -s nullglob
for fuzzer in "$root"/build-fuzz/fuzz/*; do
  [ -x "$fuzzer" ] || continue
  name="$(basename "$fuzzer")"
  corpus="$root/build-fuzz/corpus/$name"
  mkdir -p "$corpus"
  seeds="$root/tests/fuzz/seeds/$name"
  echo "-- $name"
  "$fuzzer" -max_total_time="${UNISON_FUZZ_SECONDS:-60}" -max_len=16384 -print_final_stats=1 \
    "$corpus" $( [ -d "$seeds" ] && echo "$seeds" ) 2>&1 | tail -n 12
done
echo "== builds: $(du -sch "$root"/build "$root"/build-asan "$root"/build-fuzz | tail -n 1 | cut -f 1)"
echo "== summary (build/ and build-asan/)"
python3 "$root/scripts/test_summary.py" "${reports[@]}"
