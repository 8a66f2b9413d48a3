#!/usr/bin/env bash
# The demo: describe the bundled example objects, then render one view of each into a
# one-frame BOP dataset with RGB, depth, masks, NOCS and a preview. (Issue 4 turns this into
# many views per object with `ov9d render single` and checks the result.)
set -euo pipefail
ov9d=${1:-build/ov9d}
here=$(cd "$(dirname "$0")" && pwd)
out=${OV9D_DEMO_OUT:-demo-out}
objects=$here/objects

"$ov9d" --version
echo
"$ov9d" info "$objects/objectset.json"
echo

# The units repeat objectset.json's (render frame takes one mesh, not a set).
render() {
    local name=$1 mesh=$2
    shift 2
    "$ov9d" render frame --object "$objects/$mesh" --name "$name" "$@" --out "$out/$name" \
        --spp 64 --force \
        2>"$out/$name.log"
}
mkdir -p "$out"
render bottle_001 bottle_001/fuze.obj --unit m --azimuth 60 --elevation 10
render can_001 can_001/cylinder.stl --scale-to-mm 15 --elevation 40
render duck_001 duck_001/Duck.glb --scale-to-mm 100 --azimuth 120 --elevation 30
render teapot_001 teapot_001/teapot.stl --scale-to-mm 3 --azimuth 200 --elevation 35
echo
echo "previews (RGB | depth | mask | NOCS):"
for name in bottle_001 can_001 duck_001 teapot_001; do echo "  $out/$name/preview.png"; done
