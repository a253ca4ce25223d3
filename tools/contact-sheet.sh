#!/usr/bin/env bash
# Writes docs/synthetic-actor.png: the built-in synthetic actor's photos (each expression
# from its two directions) and a row of true views. Rerunnable; the output is the same
# bytes every time.
#   usage: tools/contact-sheet.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/synthetic-actor.png}"
build_dir="$(bash tools/build.sh)"
mkdir -p "$(dirname "$out")"
"$build_dir/omokage" actor synth --sheet "$out"
echo "wrote $out ($(stat -c %s "$out") bytes)" >&2
