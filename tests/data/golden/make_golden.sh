#!/usr/bin/env bash
# Renders the golden datasets and prints their digests, one `sha256  path` line per file (the
# bookkeeping under .ov9d/ left out), in the format of tests/data/golden/*.sha256. The test
# tests/generate/golden_dataset_test.cpp runs the same commands and compares. To accept a change
# of bytes on purpose: tests/data/golden/make_golden.sh build/ov9d OUT_DIR, then copy
# OUT_DIR/*.sha256 here, and say in the commit which files changed and why.
set -euo pipefail
ov9d=$(realpath "$1")
mkdir -p "$2"
out=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
digest() {  # folder → sorted digests of its files
    (cd "$1" && find . -type f -not -path './.ov9d/*' | LC_ALL=C sort | sed 's|^\./||' |
        xargs -d '\n' sha256sum)
}
rm -rf "$out/single" "$out/frame"
"$ov9d" render single --objects "$root/examples/objects" --recipe "$here/recipe.json" \
    --annotations "$root/annotations" --views 2 --out "$out/single" >/dev/null 2>&1
digest "$out/single" >"$out/render_single.sha256"
# objects.json keeps --object as given: relative to the checkout, so the bytes do not depend on
# where it is.
(cd "$root" && "$ov9d" render frame --object tests/data/meshes/fuze.obj --unit m \
    --out "$out/frame" --spp 4 --width 160 --height 120 >/dev/null 2>&1)
digest "$out/frame" >"$out/render_frame.sha256"
echo "wrote $out/render_single.sha256 and $out/render_frame.sha256"
