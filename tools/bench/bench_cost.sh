#!/bin/bash
# The cost model of a full OO3D-9D regeneration, from measured frame rates of this machine:
# `render single` with scenes/oo3d9d_single.json (full settings: 640×480, 64 spp) on the
# example objects, on 1 thread and on every core; `render multi` with scenes/oo3d9d_multi.json
# (full settings) for a few scenes of the example objects on every core, physics included.
# Prints frames per second per core and what they mean for OO3D-9D's 5,371 objects × 1,000
# views and 100,000 scenes × 5 captures: core-hours, and wall time on NODES nodes of CORES.
#   tools/bench/bench_cost.sh build/ov9d [VIEWS=10] [SCENES=1] [NODES=10] [CORES=64]
set -euo pipefail
ov9d=$(realpath "${1:?ov9d binary}")
views=${2:-10} scenes=${3:-1} nodes=${4:-10} cores_per_node=${5:-64}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/ov9d_cost_XXXXXX)
trap 'rm -rf "$work"' EXIT
cores=$(nproc)
objects=$(find "$src/examples/objects" -mindepth 1 -maxdepth 1 -type d | wc -l)

# Seconds a command takes, wall clock.
timed() {
    local t0 t1
    t0=$(date +%s.%N)
    "$@" >/dev/null 2>"$work/last.err" || { cat "$work/last.err" >&2; exit 1; }
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}

render_single() {  # threads out
    "$ov9d" render single --objects "$src/examples/objects" --recipe "$src/scenes/oo3d9d_single.json" \
        --annotations "$src/annotations" --views "$views" --jobs "$1" --out "$work/$2"
}
render_multi() {  # threads out
    "$ov9d" render multi --objects "$src/examples/objects" --recipe "$src/scenes/oo3d9d_multi.json" \
        --annotations "$src/annotations" --scenes "$scenes" --jobs "$1" --out "$work/$2"
}

single_frames=$((objects * views))
s1=$(timed render_single 1 single_1)
sn=$(timed render_single "$cores" single_n)
mn=$(timed render_multi "$cores" multi_n)
multi_frames=$(find "$work/multi_n" -path '*/rgb/*' -type f | wc -l)

awk -v sf="$single_frames" -v s1="$s1" -v sn="$sn" -v mf="$multi_frames" -v mn="$mn" \
    -v cores="$cores" -v nodes="$nodes" -v cpn="$cores_per_node" -v views="$views" \
    -v scenes="$scenes" -v objects="$objects" 'BEGIN {
    single_1 = sf / s1; single_n = sf / sn / cores; multi_n = mf / mn / cores
    printf "machine: %d cores (%s)\n", cores, ENVIRON["OV9D_MACHINE"] != "" ? ENVIRON["OV9D_MACHINE"] : "this machine"
    printf "render single, oo3d9d_single.json (640x480, 64 spp), %d objects x %d views = %d frames:\n", objects, views, sf
    printf "  1 thread: %.1f s, %.3f frames/s per core\n", s1, single_1
    printf "  %d threads: %.1f s, %.3f frames/s per core (%.2f frames/s)\n", cores, sn, single_n, sf / sn
    printf "render multi, oo3d9d_multi.json (640x480, 64 spp), %d scene(s), %d frames, physics included:\n", scenes, mf
    printf "  %d threads: %.1f s, %.4f frames/s per core (%.1f s per frame per core)\n", cores, mn, multi_n, 1 / multi_n
    single_total = 5371 * 1000; multi_total = 100000 * 5
    ch_single = single_total / single_n / 3600; ch_multi = multi_total / multi_n / 3600
    printf "OO3D-9D at these rates (per core on %d threads):\n", cores
    printf "  single-object: %d frames, %.0f core-hours\n", single_total, ch_single
    printf "  multi-object:  %d frames, %.0f core-hours\n", multi_total, ch_multi
    printf "  total: %.0f core-hours; on %d nodes x %d cores: %.1f days of wall time\n", ch_single + ch_multi, nodes, cpn, (ch_single + ch_multi) / (nodes * cpn) / 24
    printf "BENCH cost single_fps_per_core=%.4f single_fps_per_core_1thread=%.4f multi_fps_per_core=%.5f oo3d9d_core_hours=%.0f\n", single_n, single_1, multi_n, ch_single + ch_multi
}'
