#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, runs every test in parallel,
# first in the normal build, then in an AddressSanitizer + UndefinedBehaviorSanitizer
# build, then fuzzes every file reader for a short time (tools/fuzz.sh). --quick runs
# the normal build only, --sanitize the sanitizer build only, --fuzz the fuzzing only.
set -euo pipefail
cd "$(dirname "$0")/.."

run_suite() {
  local build_dir
  build_dir=$(bash tools/build.sh "$@")
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$PWD/tests/lsan-suppressions.txt" \
    ctest --test-dir "$build_dir" -j "$(nproc)" --output-on-failure --timeout 900
}

case "${1:-}" in
  "") run_suite && run_suite --sanitize && bash tools/fuzz.sh 20 ;;
  --quick) run_suite ;;
  --sanitize) run_suite --sanitize ;;
  --fuzz) bash tools/fuzz.sh 20 ;;
  *) echo "usage: tools/run-tests.sh [--quick|--sanitize|--fuzz]" >&2; exit 2 ;;
esac
