// A BOP dataset on disk: its splits, scenes and images, found without reading the images.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ov9d {

struct SceneDir {
    std::string split;  // e.g. "train_pbr", or "" when scenes sit at the root
    std::string name;   // folder name: "000001" or "bottle_001_000"
    std::string path;
    int images = 0;     // entries of scene_gt.json (or scene_camera.json)
    int instances = 0;  // gt instances over all images
};

struct DatasetSummary {
    std::string root;
    std::vector<SceneDir> scenes;
    std::vector<int> obj_ids;  // from models/models_info.json when present
    int images = 0;
    int instances = 0;
};

// (split, scene folder name) of every scene below `root` (a folder with scene_gt.json or
// scene_camera.json at depth 1, split "", or at depth 2), sorted, hidden folders skipped,
// without reading any file. Never throws: an unreadable folder counts as empty.
std::vector<std::pair<std::string, std::string>> list_scene_dirs(const std::string& root);

// True if `root` looks like a BOP dataset (a scene folder with scene_gt.json or scene_camera.json
// below it, at depth 1 or 2).
// Hidden folders (names starting with '.') are skipped. Never throws.
bool is_bop_dataset(const std::string& root);
// Scenes sorted by (split, name), byte order. Reads each scene's scene_gt.json (or
// scene_camera.json) with the typed readers, so a broken one raises its ov9d::Error; throws
// too when `root` is missing, not a folder, or holds no scene.
DatasetSummary scan_dataset(const std::string& root);

}  // namespace ov9d
