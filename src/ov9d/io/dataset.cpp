#include "ov9d/io/dataset.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset_layout.h"

namespace ov9d {

namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

bool is_scene_dir(const fs::path& dir) {
    return is_file(dir / "scene_gt.json") || is_file(dir / "scene_camera.json");
}

// Sub-folders by name, in byte order so every run sees the same order; hidden ones (our own
// temporaries, .git) skipped. Unreadable folders count as empty.
std::vector<std::string> sub_folders(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code type_ec;
        if (name.empty() || name[0] == '.' || !it->is_directory(type_ec)) continue;
        names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

// (split, scene) pairs: scenes at depth 1 have split "". A folder that is a scene is not
// searched further.
std::vector<std::pair<std::string, std::string>> find_scenes(const fs::path& root,
                                                             bool stop_at_first) {
    std::vector<std::pair<std::string, std::string>> scenes;
    for (const std::string& top : sub_folders(root)) {
        if (is_scene_dir(root / top)) {
            scenes.emplace_back("", top);
        } else {
            for (const std::string& scene : sub_folders(root / top))
                if (is_scene_dir(root / top / scene)) {
                    scenes.emplace_back(top, scene);
                    if (stop_at_first) return scenes;
                }
        }
        if (stop_at_first && !scenes.empty()) return scenes;
    }
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> list_scene_dirs(const std::string& root) {
    return find_scenes(root, false);
}

bool is_bop_dataset(const std::string& root) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return false;
    return !find_scenes(root, true).empty();
}

DatasetSummary scan_dataset(const std::string& root) {
    std::error_code ec;
    if (!fs::exists(root, ec)) throw Error(root, "does not exist");
    if (!fs::is_directory(root, ec)) throw Error(root, "is not a folder");

    DatasetSummary summary;
    summary.root = root;
    DatasetLayout layout;
    layout.root = root;
    for (const auto& [split, name] : find_scenes(root, false)) {
        SceneDir scene;
        scene.split = split;
        scene.name = name;
        scene.path = layout.scene_dir(split, name);
        const std::string gt_path = layout.scene_file(split, name, "scene_gt.json");
        if (is_file(gt_path)) {
            const SceneGt gt = read_scene_gt(gt_path);
            scene.images = int(gt.size());
            for (const auto& [im_id, instances] : gt) scene.instances += int(instances.size());
        } else {
            scene.images =
                int(read_scene_camera(layout.scene_file(split, name, "scene_camera.json")).size());
        }
        summary.images += scene.images;
        summary.instances += scene.instances;
        summary.scenes.push_back(std::move(scene));
    }
    if (summary.scenes.empty())
        throw Error(root,
                    "not a BOP dataset: no <scene>/scene_gt.json or "
                    "<split>/<scene>/scene_gt.json (or scene_camera.json) below it");

    const std::string models_info = layout.models_info_json();
    if (is_file(models_info))
        for (const auto& [obj_id, info] : read_models_info(models_info))
            summary.obj_ids.push_back(obj_id);
    return summary;
}

}  // namespace ov9d
