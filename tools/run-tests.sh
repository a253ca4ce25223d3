#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds once, runs every test in
# parallel. With --sanitize, the same tests in an AddressSanitizer +
# UndefinedBehaviorSanitizer build; with --all, both.
set -euo pipefail
cd "$(dirname "$0")/.."

run_suite() {
  local build_dir
  build_dir=$(bash tools/build.sh "$@")
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build_dir" -j "$(nproc)" --output-on-failure --timeout 900
}

case "${1:-}" in
  --all) run_suite && run_suite --sanitize ;;
  --sanitize) run_suite --sanitize ;;
  "") run_suite ;;
  *) echo "usage: tools/run-tests.sh [--sanitize|--all]" >&2; exit 2 ;;
esac
