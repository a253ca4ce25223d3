#!/usr/bin/env bash
# Writes docs/photo-actor-sheet.png: an actor built by 'omokage actor build' from a real
# photo (scikit-image's astronaut, from python3-skimage) and its mirror image as a second
# direction, as 'omokage actor sheet' shows it: the photos with their points, outline
# and mesh, and the actor drawn turned to yaw -20..20 (beyond the two photos, which are
# a few degrees apart).
#   usage: tools/photo-actor-sheet.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/photo-actor-sheet.png}"
photo=/usr/lib/python3/dist-packages/skimage/data/astronaut.png
[ -f "$photo" ] || { echo "$photo is missing: run tools/install-deps.sh (python3-skimage)" >&2; exit 2; }
build_dir="$(bash tools/build.sh)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$photo" "$work" <<'PY'
import sys
from PIL import Image, ImageOps
photo = Image.open(sys.argv[1]).convert("RGB")
photo.save(sys.argv[2] + "/astronaut.png")
ImageOps.mirror(photo).save(sys.argv[2] + "/mirrored.png")
PY
"$build_dir/omokage" actor build "$work/astronaut.png" "$work/mirrored.png" -o "$work/actor" 2>/dev/null
mkdir -p "$(dirname "$out")"
"$build_dir/omokage" actor sheet "$work/actor" --tile 400 --turns -20,-10,0,10,20 -o "$out"
