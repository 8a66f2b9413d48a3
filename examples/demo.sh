#!/usr/bin/env bash
# The demo: the bundled example objects, rendered with OO3D-9D's single-object recipe (10 views
# each instead of 1000) into a BOP dataset with RGB-D, masks, NOCS and 9D ground truth, then
# verified with `ov9d check`, and posed again from its depth and masks by the estimators: the PCA
# baseline, and NOCS → Umeyama + RANSAC on the dataset's own NOCS maps, clean and corrupted
# (σ 0.01 noise, 30% outliers). Writes demo-out/oo3d9d_single/contact_sheet.png to look at and
# demo-out/predictions_*.json.
set -euo pipefail
ov9d=${1:-build/ov9d}
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OV9D_DEMO_OUT:-demo-out}
views=${OV9D_DEMO_VIEWS:-10}
dataset=$out/oo3d9d_single

"$ov9d" --version
echo
"$ov9d" info "$root/examples/objects"
echo

mkdir -p "$out"
# --force: a demo run replaces the previous demo's dataset if the recipe changed.
"$ov9d" render single --objects "$root/examples/objects" \
    --recipe "$root/scenes/oo3d9d_single.json" --annotations "$root/annotations" \
    --views "$views" --out "$dataset" --force
echo
"$ov9d" check "$dataset"
echo
"$ov9d" info "$dataset"
echo
"$ov9d" estimate --dataset "$dataset" --method pca --out "$out/predictions_pca.json"
echo
"$ov9d" estimate --dataset "$dataset" --method nocs --nocs gt --out "$out/predictions_oracle.json"
echo
"$ov9d" estimate --dataset "$dataset" --method nocs --nocs gt --noise 0.01 --outliers 0.3 \
    --out "$out/predictions_noisy.json"
echo
echo "contact sheet (one row per object, its views): $dataset/contact_sheet.png"
echo "(scoring the predictions, ov9d eval, is the next issue)"
