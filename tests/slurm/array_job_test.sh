#!/bin/bash
# ctest slurm.array_job: ov9d on a real Slurm cluster (one node on localhost). Submits
# examples/slurm's job array (4 units of a small `render single` job) and its dependent merge,
# waits, and checks the merged dataset with `ov9d check` and against the same job run in one
# process: byte-identical. Then again with one task killed mid-run by scancel: the merge never
# runs, `ov9d plan --incomplete` names the unit, it is resubmitted alone, and the merge gives
# the same bytes.
#   array_job_test.sh OV9D SOURCE_DIR
set -euo pipefail
if [ "$(id -u)" != 0 ]; then
    # ctest reports 77 as skipped (SKIP_RETURN_CODE); CI and `make test` on Debian run as root.
    echo "slurm.array_job: skipped: starting munged, slurmctld and slurmd needs root"
    exit 77
fi
ov9d=$(realpath "${1:?ov9d binary}") src=$(realpath "${2:?source folder}")
work=$(mktemp -d /tmp/ov9d_slurm_XXXXXX)
cluster=$work/cluster
export SLURM_CONF=$cluster/slurm.conf
trap '"$src/tests/slurm/one_node_cluster.sh" stop "$cluster"; rm -rf "$work"' EXIT
"$src/tests/slurm/one_node_cluster.sh" start "$cluster"

cat >"$work/recipe.json" <<'JSON'
{"views": 12, "camera": {"width": 160, "height": 120}, "spp": 128, "rgb": "png", "seed": 21}
JSON
export OV9D=$ov9d UNITS=4 OBJECTS=$src/examples/objects RECIPE=$work/recipe.json
export ANNOTATIONS=$src/annotations
"$ov9d" render single --objects "$OBJECTS" --recipe "$RECIPE" --annotations "$ANNOTATIONS" \
    --jobs 2 --out "$work/one" >/dev/null

# Waits until the job ids given have left the queue (finished, failed or cancelled).
wait_jobs() {
    for _ in $(seq 1 300); do
        [ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ] && return 0
        sleep 1
    done
    echo "jobs $1 still queued after 300 s" >&2
    squeue >&2
    return 1
}

# The state sacct has no record of here (no accounting): scontrol's, while the job is known.
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }

echo "== array of $UNITS units + merge"
export WORK=$work/run1
read -r _ _ array _ _ merge < <("$src/examples/slurm/submit.sh" | tr -d ,)
wait_jobs "$array,$merge"
diff -r "$work/one" "$WORK/dataset" && echo "merged dataset == one-process dataset (diff -r)"
"$ov9d" check "$WORK/dataset" | tail -1

echo "== the same with unit 1 killed by scancel while it runs"
export WORK=$work/run2
mkdir -p "$WORK"
array=$(sbatch --parsable --chdir="$WORK" --array=0-$((UNITS - 1)) --export=ALL \
    "$src/examples/slurm/render_single.sbatch")
merge=$(sbatch --parsable --chdir="$WORK" --dependency=afterok:"$array" \
    --kill-on-invalid-dep=yes --export=ALL "$src/examples/slurm/merge.sbatch")
running=no
for _ in $(seq 1 300); do
    [ "$(job_state "${array}_1")" = RUNNING ] && { running=yes; break; }
    sleep 0.2
done
[ $running = yes ] || { echo "unit 1 never ran (state '$(job_state "${array}_1")')" >&2; exit 1; }
# Into its frames (the first one written), so the rerun resumes a unit half written; a unit takes
# about a second at the recipe's 128 spp, a frame a tenth of that.
for _ in $(seq 1 300); do
    [ "$(find "$WORK/unit_1" -name '*.png' 2>/dev/null | wc -l)" -ge 1 ] && break
    sleep 0.05
done
scancel "${array}_1"
echo "cancelled unit 1 while RUNNING; its folder held $(find "$WORK/unit_1" -name '*.png' 2>/dev/null | wc -l) PNGs"
wait_jobs "$array,$merge"
[ ! -e "$WORK/dataset" ] || { echo "the merge ran although a unit was cancelled" >&2; exit 1; }
incomplete=$("$ov9d" plan single --objects "$OBJECTS" --recipe "$RECIPE" --units "$UNITS" \
    --unit-dirs "$WORK/unit_{i}" --incomplete)
echo "incomplete units: $incomplete"
[ "$incomplete" = 1 ] || { echo "expected unit 1 incomplete, got '$incomplete'" >&2; exit 1; }
again=$(sbatch --parsable --chdir="$WORK" --array="$incomplete" --export=ALL \
    "$src/examples/slurm/render_single.sbatch")
merge=$(sbatch --parsable --chdir="$WORK" --dependency=afterok:"$again" --export=ALL \
    "$src/examples/slurm/merge.sbatch")
wait_jobs "$again,$merge"
diff -r "$work/one" "$WORK/dataset" && echo "merged dataset == one-process dataset (diff -r)"
echo "slurm.array_job: passed"
