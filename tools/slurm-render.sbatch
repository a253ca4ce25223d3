#!/usr/bin/env bash
# One piece of a render, or one variation of a sweep, as a task of a Slurm job array:
# task K renders frames [K*F/N, (K+1)*F/N) of a timeline's F frames into
# OUT.mp4.pieces/K.mp4 (N = the array's size), or variation K of a sweep. Submit it
# with tools/slurm-render.sh, which also joins the pieces (README, "Rendering on several
# machines"); by hand:
#   sbatch --array=0-7 tools/slurm-render.sbatch TIMELINE.yaml OUT.mp4
#   sbatch --array=0-99 tools/slurm-render.sbatch SWEEP.yaml
# OMOKAGE names the program (default: omokage on the PATH); OMOKAGE_RENDER_OPTIONS adds
# options to the render call. Outside Slurm, SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT say which piece of how many.
#SBATCH --job-name=omokage
#SBATCH --cpus-per-task=2
#SBATCH --output=omokage-%A_%a.log
set -euo pipefail
omokage=${OMOKAGE:-omokage}
read -r -a render_options <<< "${OMOKAGE_RENDER_OPTIONS:-}"
timeline=$1
task=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=0-N}
summary=$("$omokage" check "$timeline")
if [[ "$summary" =~ ^ok:\ sweep ]]; then
  exec "$omokage" render "$timeline" --variation "$task" --quiet "${render_options[@]}"
fi
output=${2:?give the joined video: TIMELINE.yaml OUT.mp4}
pieces=${SLURM_ARRAY_TASK_COUNT:?the size of the array (sbatch --array sets it)}
[[ "$summary" =~ ,\ ([0-9]+)\ frames\ at ]] || { echo "slurm-render.sbatch: cannot read '$summary'" >&2; exit 1; }
frames=${BASH_REMATCH[1]}
mkdir -p "$output.pieces"
exec "$omokage" render "$timeline" --frames $((task * frames / pieces)):$(((task + 1) * frames / pieces)) \
  -o "$output.pieces/$(printf %05d "$task").${output##*.}" --quiet "${render_options[@]}"
