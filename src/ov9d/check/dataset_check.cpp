#include "ov9d/check/dataset_check.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <tbb/parallel_for.h>

#include "ov9d/check/check_inputs.h"
#include "ov9d/core/error.h"
#include "ov9d/io/dataset.h"

namespace ov9d {

namespace fs = std::filesystem;
using check_detail::DatasetData;
using check_detail::FindingList;
using check_detail::ImageStats;
using check_detail::SceneData;

namespace {

// First use of each obj_id ("train/000001/scene_gt.json im 3"), for models findings.
std::map<int, std::string> used_obj_ids(const std::vector<SceneData>& scenes) {
    std::map<int, std::string> used;
    for (const SceneData& scene : scenes)
        for (const auto& [im_id, entries] : scene.gt) {
            if (!entries) continue;
            for (const auto& gt : *entries)
                if (gt)
                    used.emplace(gt->obj_id,
                                 scene.file("scene_gt.json") + " im " + std::to_string(im_id));
        }
    return used;
}

void count(CheckReport* report) {
    for (const Finding& f : report->findings) {
        if (f.severity == Severity::Error) ++report->errors;
        if (f.severity == Severity::Warning) ++report->warnings;
        if (f.severity == Severity::Info) ++report->infos;
    }
}

}  // namespace

namespace check_detail {

void FindingList::add(Severity severity, std::string check, std::string file, int im_id,
                      int gt_index, std::string message) {
    Finding f;
    f.severity = severity;
    f.check = std::move(check);
    f.file = std::move(file);
    f.scene = scene_;
    f.im_id = im_id;
    f.gt_index = gt_index;
    f.message = std::move(message);
    items_.push_back(std::move(f));
}

}  // namespace check_detail

CheckReport check_dataset(const std::string& root, const CheckOptions& options) {
    std::error_code ec;
    if (!fs::exists(root, ec)) throw Error(root, "does not exist");
    if (!fs::is_directory(root, ec)) throw Error(root, "is not a folder");
    if (!is_bop_dataset(root))
        throw Error(root,
                    "not a BOP dataset: no <scene>/scene_gt.json or <split>/<scene>/scene_gt.json "
                    "(or scene_camera.json) below it");

    CheckReport report;
    report.root = root;
    FindingList dataset_findings;
    const DatasetData dataset = check_detail::read_dataset_files(root, options, &dataset_findings);

    std::vector<SceneData> scenes;
    std::vector<FindingList> scene_findings;
    for (const auto& [split, name] : check_detail::find_scene_dirs(root)) {
        scene_findings.emplace_back(split.empty() ? name : split + "/" + name);
        scenes.push_back(
            check_detail::read_scene(root, split, name, dataset, &scene_findings.back()));
    }
    report.scenes = int(scenes.size());

    const std::map<int, std::string> used = used_obj_ids(scenes);
    check_detail::check_used_objects(dataset, used, &dataset_findings);
    if (options.models)
        check_detail::check_models(dataset, used, &dataset_findings, &report.models);

    // One task per image; each has its own findings, merged in a fixed order afterwards.
    std::vector<std::pair<size_t, int>> images;  // (scene index, im_id)
    for (size_t s = 0; s < scenes.size(); ++s)
        for (int im_id : scenes[s].im_ids) images.emplace_back(s, im_id);
    std::vector<FindingList> image_findings;
    image_findings.reserve(images.size());
    for (const auto& [s, im_id] : images) image_findings.emplace_back(scenes[s].key);
    std::vector<ImageStats> image_stats(images.size());
    if (options.on_phase) options.on_phase("images", images.size());
    tbb::parallel_for(size_t(0), images.size(), [&](size_t i) {
        const auto& [s, im_id] = images[i];
        check_detail::check_image(dataset, scenes[s], im_id, &image_findings[i], &image_stats[i]);
        if (options.on_item) options.on_item();
    });
    report.images = int(images.size());
    for (const ImageStats& stats : image_stats) {
        report.instances += stats.instances;
        report.nocs_pixels += stats.nocs_pixels;
    }

    auto take = [&report](FindingList& list) {
        for (Finding& f : list.items()) report.findings.push_back(std::move(f));
    };
    take(dataset_findings);
    for (FindingList& list : scene_findings) take(list);
    for (FindingList& list : image_findings) take(list);
    std::stable_sort(report.findings.begin(), report.findings.end(), finding_less);
    count(&report);
    return report;
}

}  // namespace ov9d
