#!/usr/bin/env bash
# Configures and builds omokage into build/ (or build-sanitize/ with --sanitize).
# Installs the Debian packages it needs first. Prints the build folder on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

build_dir=build
# The normal build is kept warning-free: a new warning fails the test command.
cmake_args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMOKAGE_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  cmake_args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMOKAGE_SANITIZE=ON
              -DOMOKAGE_BENCHMARKS=OFF -DOMOKAGE_WERROR=OFF)
fi
cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$(nproc)" >&2
echo "$build_dir"
