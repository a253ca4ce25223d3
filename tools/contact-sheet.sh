#!/usr/bin/env bash
# Writes docs/synthetic-actor.png: the built-in synthetic actor's photos (each expression
# from its two directions, neutral from four) and a row of true views; and
# docs/synthesis-vs-truth.png: true views at novel poses and mixes, the engine's synthesis
# there, and the error.
# Rerunnable; the output is the same bytes every time.
#   usage: tools/contact-sheet.sh [OUT.png [QUALITY.png]]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/synthetic-actor.png}"
quality="${2:-docs/synthesis-vs-truth.png}"
build_dir="$(bash tools/build.sh)"
mkdir -p "$(dirname "$out")" "$(dirname "$quality")"
"$build_dir/omokage" actor synth --sheet "$out"
"$build_dir/omokage" actor synth --quality-sheet "$quality"
echo "wrote $out ($(stat -c %s "$out") bytes) and $quality ($(stat -c %s "$quality") bytes)" >&2
