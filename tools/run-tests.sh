#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, runs every test in parallel,
# first in the normal build, then in an AddressSanitizer + UndefinedBehaviorSanitizer
# build. --quick runs the normal build only, --sanitize the sanitizer build only.
set -euo pipefail
cd "$(dirname "$0")/.."

run_suite() {
  local build_dir
  build_dir=$(bash tools/build.sh "$@")
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build_dir" -j "$(nproc)" --output-on-failure --timeout 900
}

case "${1:-}" in
  "") run_suite && run_suite --sanitize ;;
  --quick) run_suite ;;
  --sanitize) run_suite --sanitize ;;
  *) echo "usage: tools/run-tests.sh [--quick|--sanitize]" >&2; exit 2 ;;
esac
