#!/usr/bin/env bash
# Installs every Debian 12 package omokage needs to build, test and run.
# Idempotent: prints nothing and touches nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev                         # linear algebra (geometry engine)
  libopencv-dev                         # images: matrices, warping, drawing
  libpng-dev libturbojpeg0-dev          # image files: PNG and JPEG
  libexif-dev                           # the orientation of camera JPEGs
  libyaml-cpp-dev                       # actor manifests and timelines
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libswresample-dev
  libx264-dev                           # H.264 through libavcodec
  libdlib-dev libdlib-data              # face detection and the 68-point model
  python3-skimage                       # tests: its astronaut.png is a real face photo for detection
  libespeak-ng-dev espeak-ng-data       # speech synthesis with phoneme events
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us   # phonemes heard in recordings without timing
  pocketsphinx-testdata                 # tests and benchmarks: real recorded English speech
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  clang libclang-rt-14-dev              # fuzzing: libFuzzer (tools/fuzz.sh)
  clang-format                          # tests: the layout check of every C++ file (tools/check-format.sh)
  parallel                              # GNU parallel: renders over several machines (tools/render-parallel.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "omokage: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
