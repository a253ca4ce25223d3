#!/usr/bin/env bash
# Configures and builds omokage into build/ (or build-sanitize/ with --sanitize).
# Installs the Debian packages it needs first. Prints the build folder on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

build_dir=build
cmake_args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  cmake_args+=(-DOMOKAGE_SANITIZE=ON -DOMOKAGE_BENCHMARKS=OFF)
fi
cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$(nproc)" >&2
echo "$build_dir"
