#!/usr/bin/env bash
# A render, or a sweep, as a Slurm job array (tools/slurm-render.sbatch, one task a
# piece) and, for a render, a job that joins the pieces once every task has succeeded.
#   tools/slurm-render.sh TIMELINE.yaml OUT.mp4 [PIECES] [SBATCH_OPTION...]   (default 8 pieces)
#   tools/slurm-render.sh SWEEP.yaml [SBATCH_OPTION...]
# The cluster's nodes need omokage, and the timeline, its actor and the output folder
# at the same path (a shared folder). OMOKAGE and OMOKAGE_RENDER_OPTIONS as in
# tools/render-parallel.sh.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
omokage=${OMOKAGE:-omokage}
timeline=$1
shift
summary=$("$omokage" check "$timeline")
if [[ "$summary" =~ ^ok:\ sweep\ .*,\ ([0-9]+)\ variations, ]]; then
  read -r -a render_options <<< "${OMOKAGE_RENDER_OPTIONS:-}"
  "$omokage" render "$timeline" --manifest-only "${render_options[@]}"
  exec sbatch --array=0-$((BASH_REMATCH[1] - 1)) "$@" "$here/slurm-render.sbatch" "$timeline"
fi
output=${1:?give the joined video: TIMELINE.yaml OUT.mp4 [PIECES]}
shift
pieces=8
if [[ "${1:-}" =~ ^[1-9][0-9]*$ ]]; then
  pieces=$1
  shift
fi
array=$(sbatch --parsable --array=0-$((pieces - 1)) "$@" "$here/slurm-render.sbatch" \
          "$timeline" "$output")
sbatch --dependency=afterok:"${array%%;*}" --job-name=omokage-join "$@" \
  --wrap "'$omokage' join '$output.pieces'/*.${output##*.} -o '$output' && rm -rf '$output.pieces'"
