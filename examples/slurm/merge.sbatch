#!/bin/bash
# After every unit of the array finished (submit.sh queues it with --dependency=afterok):
# the units into one dataset, then verified.
#SBATCH --job-name=ov9d-merge
#SBATCH --cpus-per-task=2
#SBATCH --output=%x_%j.log
set -euo pipefail
: "${OV9D:=ov9d}" "${UNITS:?}" "${WORK:?}"
units=()
for ((i = 0; i < UNITS; i++)); do units+=("$WORK/unit_$i"); done
"$OV9D" merge "${units[@]}" --out "$WORK/dataset"
"$OV9D" check "$WORK/dataset"
