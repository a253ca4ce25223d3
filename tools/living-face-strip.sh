#!/usr/bin/env bash
# Writes docs/living-face-strip.png: frames of timelines/living-face.yaml (the six basic
# expressions, speech, the gaze and a blink) side by side, as `omokage still --times` draws them.
# Rerunnable; the output is the same bytes every time.
#   usage: tools/living-face-strip.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/living-face-strip.png}"
build_dir="$(bash tools/build.sh)"
mkdir -p "$(dirname "$out")"
"$build_dir/omokage" still timelines/living-face.yaml --times 1.5,3,4.5,6,7.5,9,11.4,12.2,12.6,13 \
  --tile 180 -o "$out"
echo "wrote $out ($(stat -c %s "$out") bytes)" >&2
