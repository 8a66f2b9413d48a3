#!/bin/bash
# One work unit of an `ov9d render single` job per array task: task i renders unit i/N into
# $WORK/unit_i. Submit with submit.sh (which sets the array size and queues the merge), or:
#   sbatch --array=0-$((UNITS-1)) --export=ALL,UNITS=8,OBJECTS=...,RECIPE=...,WORK=... render_single.sbatch
#SBATCH --job-name=ov9d-render
#SBATCH --cpus-per-task=2
#SBATCH --output=%x_%A_%a.log
set -euo pipefail
: "${OV9D:=ov9d}" "${UNITS:?UNITS: how many units}" "${OBJECTS:?}" "${RECIPE:?}" "${WORK:?}"
unit=${SLURM_ARRAY_TASK_ID:?run as a job array task}
# A unit is idempotent: a task that died (or was cancelled) is simply run again.
exec "$OV9D" render single --objects "$OBJECTS" --recipe "$RECIPE" \
    ${ANNOTATIONS:+--annotations "$ANNOTATIONS"} ${VIEWS:+--views "$VIEWS"} \
    --unit "$unit/$UNITS" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$WORK/unit_$unit"
