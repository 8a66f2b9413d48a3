#!/usr/bin/env bash
# Runs the renderer benchmarks and writes tools/bench/results.md. Builds nothing: build first,
#   cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench -j2
# Usage: tools/bench/run_all.sh [--quick] [--no-cycles]
#   --quick      shorter measurements and references (a smoke test, not numbers to quote),
#                written to /tmp/ov9d_bench_results_quick.md
#   --no-cycles  skip Blender Cycles in bench_rgb
# Environment: OV9D_BENCH_BUILD (build folder, default build-bench at the repository root),
#   OV9D_BENCH_WAIT (seconds to wait for a quiet machine first, default 300).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${OV9D_BENCH_BUILD:-$root/build-bench}/tools/bench
out=$here/results.md
wait_max=${OV9D_BENCH_WAIT:-300}

gt_args=(--min-seconds 2)
rgb_args=()
frame_args=()
for arg in "$@"; do
    case $arg in
        --quick)
            gt_args=(--min-seconds 0.3)
            rgb_args+=(--ref-spp 512 --cycles-ref-spp 256 --min-seconds 0.2)
            frame_args+=(--ref-spp 256 --cycles-ref-spp 128 --spp 16 32 --runs 1)
            out=/tmp/ov9d_bench_results_quick.md ;;  # never over the real results
        --no-cycles) rgb_args+=(--no-cycles); frame_args+=(--no-cycles) ;;
        *) echo "unknown argument: $arg" >&2; exit 2 ;;
    esac
done
for b in bench_gt bench_rgb bench_memory bench_frame; do
    [[ -x $bin/$b ]] || { echo "error: $bin/$b not built (see the header of $0)" >&2; exit 1; }
done

# Percent of both cores busy over the next 2 s (from /proc/stat), i.e. what others use now;
# the load average lags by a minute.
busy() {
    local a b
    a=$(head -1 /proc/stat)
    sleep 2
    b=$(head -1 /proc/stat)
    echo "$a" "$b" | awk '{n = (NF - 2) / 2; for (i = 2; i <= n + 1; i++) { d = $(i + n + 1) - $i;
        t += d; if (i == 5 || i == 6) idle += d } printf "%d", 100 * (t - idle) / (t ? t : 1) }'
}
# Others' builds on a 2-core machine halve what a benchmark sees: wait a while for quiet.
waited=0
while (($(busy) > 10)) && ((waited < wait_max)); do
    ((waited == 0)) && echo "waiting up to ${wait_max}s for the other processes to go quiet"
    sleep 8
    waited=$((waited + 10))
done
busy_start=$(busy)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # name, command...: output to the terminal and $tmp/name.txt; others' CPU use, time
    local name=$1
    shift
    local t0 others
    others=$(busy)  # before the benchmark starts: what other processes use
    t0=$SECONDS
    echo "== $name"
    "$@" | tee "$tmp/$name.txt"
    echo "$others $((SECONDS - t0))" >"$tmp/$name.meta"
}
start=$SECONDS
# The tree as the benchmarks start (others may commit while they run).
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
run bench_gt "$bin/bench_gt" "${gt_args[@]}"
run bench_rgb "$bin/bench_rgb" "${rgb_args[@]}"
run bench_memory "$bin/bench_memory"
run bench_frame "$bin/bench_frame" "${frame_args[@]}"

{
    echo "# Renderer benchmark results"
    echo
    echo "Written by tools/bench/run_all.sh${*:+ $*} on $(date -u '+%Y-%m-%d %H:%M UTC'), commit"
    echo "$commit at the start;"
    echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores;"
    echo "$(blender --version 2>/dev/null | head -1 || echo 'no Blender'). Total $((SECONDS - start)) s;"
    echo "other processes kept ${busy_start}% of the CPUs busy at the start (after waiting ${waited} s)."
    ((busy_start <= 10)) || echo "**The machine was busy: these numbers are pessimistic and noisy.**"
    for name in bench_gt bench_rgb bench_memory bench_frame; do
        read -r others secs <"$tmp/$name.meta"
        echo
        echo "## $name"
        echo
        echo "Other processes used ${others}% of the CPUs just before it started; it took $secs s."
        echo
        # Tables stay as they are; a bench's title line goes italic, other lines become bullets.
        grep -v '^BENCH ' "$tmp/$name.txt" |
            sed -e 's/^# \(.*\)/*\1*/' -e 's/^## /### /' -e '/^[|#*]/!s/^\(..*\)$/- \1/'
        echo
        echo '```'
        grep '^BENCH ' "$tmp/$name.txt"
        echo '```'
    done
} >"$out"
echo "wrote $out"
