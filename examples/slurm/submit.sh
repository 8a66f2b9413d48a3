#!/bin/bash
# Queues a whole `render single` job on Slurm: an array of UNITS tasks, one work unit each, and
# a merge that runs only if every task succeeded. Prints both job ids.
#   UNITS=8 OBJECTS=/data/omniobject3d RECIPE=scenes/oo3d9d_single.json WORK=/scratch/oo3d9d \
#       examples/slurm/submit.sh
# Failed tasks: `ov9d plan single … --units $UNITS --unit-dirs "$WORK/unit_{i}" --incomplete`
# prints their numbers; resubmit just those with `sbatch --array=<them> render_single.sbatch`,
# then the merge.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${UNITS:?}" "${OBJECTS:?}" "${RECIPE:?}" "${WORK:?}"
export OV9D=${OV9D:-ov9d} UNITS OBJECTS RECIPE WORK
mkdir -p "$WORK"
array=$(sbatch --parsable --chdir="$WORK" --array=0-$((UNITS - 1)) --export=ALL \
    "$here/render_single.sbatch")
merge=$(sbatch --parsable --chdir="$WORK" --dependency=afterok:"$array" --export=ALL \
    "$here/merge.sbatch")
echo "array job $array, merge job $merge"
