#!/usr/bin/env bash
# Runs the estimator and evaluator benchmarks (bench_nocs_fit: ov9d's NOCS pose fitting against
# the public Python aligning.py's algorithm on the same correspondences; bench_eval: ov9d eval
# on 100,000 predictions) and writes
# tools/bench/results_estimate.md. Builds nothing: build first,
#   cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench -j2
# The Python side needs Debian's numpy: apt-get install python3-numpy.
# Environment: OV9D_BENCH_BUILD (build folder, default build-bench at the repository root).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${OV9D_BENCH_BUILD:-$root/build-bench}/tools/bench
out=$here/results_estimate.md
for b in bench_nocs_fit bench_eval; do
    [[ -x $bin/$b ]] || { echo "error: $bin/$b not built (see $0)" >&2; exit 1; }
done
/usr/bin/python3 -c 'import numpy' 2>/dev/null ||
    { echo "error: Debian's python3-numpy is missing: apt-get install python3-numpy" >&2; exit 1; }

commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for outliers in 0.3 0.5; do
    echo "== bench_nocs_fit --outliers $outliers"
    "$bin/bench_nocs_fit" --outliers "$outliers" | tee -a "$tmp/nocs_fit.txt"
    echo >>"$tmp/nocs_fit.txt"
done
echo "== bench_eval --compat"
"$bin/bench_eval" --compat | tee "$tmp/eval.txt"
{
    echo "# Estimator benchmark results"
    echo
    echo "Written by tools/bench/run_estimate.sh on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $commit;"
    echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), one core for each side;"
    echo "$(/usr/bin/python3 -c 'import sys, numpy; print("Python", sys.version.split()[0], "numpy", numpy.__version__)')."
    echo
    echo "## bench_nocs_fit (5,000 correspondences, NOCS noise σ 0.005)"
    echo
    grep -v '^BENCH ' "$tmp/nocs_fit.txt" | sed -e '/^[|#*]/!s/^\(..*\)$/- \1/'
    echo '```'
    grep '^BENCH ' "$tmp/nocs_fit.txt"
    echo '```'
    echo
    echo "## bench_eval (100,000 synthetic predictions, 2 threads)"
    echo
    grep -v '^BENCH ' "$tmp/eval.txt" | sed -e '/^[|#*]/!s/^\(..*\)$/- \1/'
    echo '```'
    grep '^BENCH ' "$tmp/eval.txt"
    echo '```'
} >"$out"
echo "wrote $out"
