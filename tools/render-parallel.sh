#!/usr/bin/env bash
# One render, or a sweep, spread over several machines with GNU parallel: each piece is
# one `omokage render` call (a range of frames, or one variation of a sweep), and the
# pieces of a video are joined without re-encoding (`omokage join`). README, "Rendering
# on several machines".
#
#   tools/render-parallel.sh TIMELINE.yaml OUT.mp4 [PIECES] [-- PARALLEL_OPTION...]
#       frames in PIECES ranges (default 8), joined into OUT.mp4 (or .mov)
#   tools/render-parallel.sh SWEEP.yaml [-- PARALLEL_OPTION...]
#       every variation of a sweep to its own files (the sweep's `output:` and `data:`),
#       and its manifest
#
# PARALLEL_OPTIONs go to GNU parallel: `--sshloginfile hosts.txt` runs the pieces on the
# machines listed there (each needs omokage, and the timeline, its actor and the output
# folder at the same path: a shared folder), `-j 2` two at a time per machine.
# Without any, the pieces run on this machine, one per core. OMOKAGE names the program
# (default: omokage on the PATH); OMOKAGE_RENDER_OPTIONS adds options to every render
# call (e.g. "--crf 20 --threads 2"); every piece of a video must get the same ones.
set -euo pipefail

usage() {
  sed -n '8,11p' "$0" | sed 's/^#   //' >&2
  exit 2
}

omokage=${OMOKAGE:-omokage}
read -r -a render_options <<< "${OMOKAGE_RENDER_OPTIONS:-}"
args=() parallel_options=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then
    shift
    parallel_options=("$@")
    break
  fi
  args+=("$1")
  shift
done
[ ${#args[@]} -ge 1 ] || usage
timeline=${args[0]}
command -v parallel > /dev/null || { echo "render-parallel.sh: needs GNU parallel (apt-get install parallel)" >&2; exit 2; }

# `omokage check` gives the length: "ok: timeline T, 90 frames at 30 fps (3 s)" or
# "ok: sweep S, 100 variations, ..."; it also stops a bad file before any work.
summary=$("$omokage" check "$timeline")
if [[ "$summary" =~ ^ok:\ sweep\ .*,\ ([0-9]+)\ variations, ]]; then
  [ ${#args[@]} -eq 1 ] || usage
  count=${BASH_REMATCH[1]}
  # The manifest first: it lists every variation whatever the pieces do.
  "$omokage" render "$timeline" --manifest-only "${render_options[@]}"
  seq 0 $((count - 1)) |
    parallel --halt now,fail=1 "${parallel_options[@]}" \
      "$omokage" render "$timeline" --variation {} --quiet "${render_options[@]}"
  exit 0
fi
[[ "$summary" =~ ,\ ([0-9]+)\ frames\ at ]] || { echo "render-parallel.sh: cannot read '$summary'" >&2; exit 1; }
frames=${BASH_REMATCH[1]}
[ ${#args[@]} -ge 2 ] && [ ${#args[@]} -le 3 ] || usage
output=${args[1]}
pieces=${args[2]:-8}
[[ "$pieces" =~ ^[1-9][0-9]*$ ]] || { echo "render-parallel.sh: PIECES must be a positive whole number" >&2; exit 2; }
[ "$pieces" -le "$frames" ] || pieces=$frames
ext=${output##*.}

# The pieces beside the output, so that every machine writes them into a folder it sees.
work="$output.pieces"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
for ((i = 0; i < pieces; i++)); do
  printf '%05d %d %d\n' "$i" $((i * frames / pieces)) $(((i + 1) * frames / pieces))
done |
  parallel --colsep ' ' --halt now,fail=1 "${parallel_options[@]}" \
    "$omokage" render "$timeline" --frames {2}:{3} -o "$work/{1}.$ext" --quiet \
    "${render_options[@]}"
"$omokage" join "$work"/*."$ext" -o "$output"
