#!/bin/bash
# One array task of a facet shade batch: task I of N shades the frames with index % N == I.
#   sbatch --array=0-15 scripts/slurm/shade_array.sbatch 'renders/gbuf.####.exr' scene.json 'out/shaded.####.exr' [facet shade flags]
# Every task writes its outputs whole (temporary + rename) and skips frames already done, so a
# cancelled or failed task is finished by submitting the same array again (or only its index:
# --array=3). FACET (default: facet on PATH) names the binary; the report of each task is its
# --json output in the job's log.
#SBATCH --job-name=facet-shade
#SBATCH --cpus-per-task=1
#SBATCH --output=facet-shade-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 INPUTS SCENE OUTPUT [facet shade flags]" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array}"
count="${SLURM_ARRAY_TASK_COUNT:-$(( ${SLURM_ARRAY_TASK_MAX:?} - ${SLURM_ARRAY_TASK_MIN:-0} + 1 ))}"
inputs="$1" scene="$2" output="$3"
shift 3
exec "${FACET:-facet}" shade "$inputs" --scene "$scene" -o "$output" \
  --shard "$(( SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} ))/$count" --json "$@"
