#!/usr/bin/env bash
# The main job, from a fresh clone: installs what it needs, builds, and renders
# timelines/demo.yaml on the built-in synthetic actor to demo.mp4 (or the path given).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=$(bash tools/build.sh)
"$build_dir/omokage" render timelines/demo.yaml -o "${1:-demo.mp4}"
