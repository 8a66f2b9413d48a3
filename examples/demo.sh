#!/usr/bin/env bash
# The demo: the bundled example objects, rendered with OO3D-9D's single-object recipe (10 views
# each instead of 1000) into a BOP dataset with RGB-D, masks, NOCS and 9D ground truth, then
# verified with `ov9d check`, posed again from its depth and masks by the estimators (the PCA
# baseline, and NOCS → Umeyama + RANSAC on the dataset's own NOCS maps, clean and corrupted:
# σ 0.01 noise, 30% outliers), scored by `ov9d eval`, and drawn by `ov9d vis`. Prints the
# table; proposes the objects' symmetries; renders two multi-object scenes (objects settled by
# physics in a room) and checks them; writes OV9D's splits and WebDataset shards (the train
# split, and instance crops of the multi-object scenes) and checks those. Writes demo-out/
# (datasets, predictions, reports, pictures, shards).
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
# Symmetry proposals for the example objects (the machine's; a person reviews them with
# `ov9d annotate serve`), beside the shipped, reviewed annotations/ they should agree with.
rm -rf "$out/annotations_proposed"
"$ov9d" annotate propose "$root/examples/objects" --out "$out/annotations_proposed"
"$ov9d" annotate export "$root/annotations" --objects "$root/examples/objects" \
    --cutoop "$out/cutoop_obj_meta.json"
echo
# --force: a demo run replaces the previous demo's dataset if the recipe changed.
"$ov9d" render single --objects "$root/examples/objects" \
    --recipe "$root/scenes/oo3d9d_single.json" --annotations "$root/annotations" \
    --views "$views" --out "$dataset" --force
echo
"$ov9d" check "$dataset"
echo
"$ov9d" info "$dataset"
echo
for method in pca oracle noisy; do
    case $method in
        pca) args=(--method pca) ;;
        oracle) args=(--method nocs --nocs gt) ;;
        noisy) args=(--method nocs --nocs gt --noise 0.01 --outliers 0.3) ;;
    esac
    "$ov9d" estimate --dataset "$dataset" "${args[@]}" --out "$out/predictions_$method.json"
    "$ov9d" eval --dataset "$dataset" --pred "$out/predictions_$method.json" \
        --out "$out/report_$method" >"$out/eval_$method.txt"
    echo
done
"$ov9d" vis --dataset "$dataset" --pred "$out/predictions_pca.json" --out "$out/vis_pca" \
    --max-images 4
echo
# Multi-object scenes: the example objects (5-20 a scene, repeated) dropped into a textured
# room, settled by physics, seen by 3 cameras each (BlenderProc's BOP recipe, smaller images).
# Rendered as 2 work units, one scene each, as two Slurm array tasks would (examples/slurm/),
# then merged into the dataset one process would have written.
"$ov9d" plan multi --objects "$root/examples/objects" \
    --recipe "$root/examples/oo3d9d_multi_demo.json" --units 2
for unit in 0 1; do
    "$ov9d" render multi --objects "$root/examples/objects" \
        --recipe "$root/examples/oo3d9d_multi_demo.json" --annotations "$root/annotations" \
        --unit "$unit/2" --out "$out/multi_units/unit_$unit" --force
done
rm -rf "$out/oo3d9d_multi"
"$ov9d" merge "$out/multi_units/unit_0" "$out/multi_units/unit_1" --out "$out/oo3d9d_multi"
echo
"$ov9d" check "$out/oo3d9d_multi"
echo
# Training shards: OV9D's splits of the single-object dataset (duck stands in for the unseen
# categories, absent here; 2 held-out views an object instead of 50), its train split as
# WebDataset shards, and the multi-object scenes as one 480×480 crop per visible instance.
"$ov9d" split --dataset "$dataset" --out "$out/splits.json" --test-categories duck \
    --views-per-instance 2
rm -rf "$out/shards_train" "$out/shards_crops"
"$ov9d" shard --dataset "$dataset" --splits "$out/splits.json" --split train \
    --shuffle-seed 0 --max-count 10 --out "$out/shards_train"
# (The crops read the two work units in place: the same shards as from the merged dataset.)
"$ov9d" shard --units "$out/multi_units/unit_0" "$out/multi_units/unit_1" --samples instance \
    --out "$out/shards_crops"
"$ov9d" check "$out/shards_train"
"$ov9d" check "$out/shards_crops"
echo
# The table: OV9D's metrics (mean over categories, %) for each estimator.
echo "| estimator | IoU25 | IoU50 | IoU75 | 5°2cm | 5°5cm | 10°5cm | 10°10cm | Rel 5°5cm | Rel 10°5cm | Rel 10°10cm |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for method in pca oracle noisy; do
    grep -m1 '^| \*\*mean\*\*' "$out/eval_$method.txt" | sed "s/^| \*\*mean\*\* | [0-9]* |/| $method |/"
done
echo
echo "reports: $out/report_{pca,oracle,noisy}/ (report.md, report.json, curves.png, instances.csv)"
echo "shards: $out/shards_train/ (train split), $out/shards_crops/ (instance crops)"
echo "symmetry proposals: $out/annotations_proposed/ (review them:"
echo "    $ov9d annotate serve $root/examples/objects --annotations $out/annotations_proposed)"
echo "pictures: $dataset/contact_sheet.png, $out/vis_pca/ (boxes: truth green, PCA blue),"
echo "          $out/oo3d9d_multi/contact_sheet.png (multi-object scenes)"
