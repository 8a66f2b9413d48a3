// The dataset of the split tests, known in memory and written to disk with the io writers: only
// what splits read (objects.json and each scene's scene_gt.json; poses are identities).
//
//   cup    25 objects (obj 1–25)    more than 20: loses 2
//   shoe   21 objects (obj 26–46)   more than 20: loses 2
//   toy     3 objects (obj 47–49)   keeps all
//   mouse   2 objects (obj 50, 51)  one of OV9D's test categories
//   bowl    obj 52, listed in objects.json but shown by no image: absent
//
// One single-object scene per object, train/<name>_000, 60 images (toy_003: 10, too few for 50
// views), and the multi-object scene train_pbr/000000: 40 images of cup 1–5, shoe 26–28 and toy 47,
// then 5 of a cup with mouse 50.
#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"

namespace ov9d::split_test {

struct TestScene {
    std::string split, name;
    std::vector<std::vector<int>> images;  // im_id → obj_ids shown
};

struct TestDataset {
    std::map<int, std::string> names, categories;  // obj_id →
    std::vector<TestScene> scenes;
};

constexpr int kViewsPerScene = 60;
constexpr int kFewViewsObject = 49;  // toy_003: 10 images
constexpr int kMultiImages = 40, kMultiMouseImages = 5;

inline bool in_multi_scene(int obj_id) {
    return (obj_id >= 1 && obj_id <= 5) || (obj_id >= 26 && obj_id <= 28) || obj_id == 47 ||
           obj_id == 50;
}

inline TestDataset split_test_dataset() {
    TestDataset d;
    int obj_id = 0;
    for (const auto& [category, count] : std::vector<std::pair<std::string, int>>{
             {"cup", 25}, {"shoe", 21}, {"toy", 3}, {"mouse", 2}, {"bowl", 1}})
        for (int k = 1; k <= count; ++k) {
            char name[64];
            std::snprintf(name, sizeof name, "%s_%03d", category.c_str(), k);
            d.names[++obj_id] = name;
            d.categories[obj_id] = category;
        }
    for (const auto& [id, name] : d.names) {
        if (d.categories[id] == "bowl") continue;
        TestScene scene{"train", name + "_000", {}};
        scene.images.assign(id == kFewViewsObject ? 10 : kViewsPerScene, {id});
        d.scenes.push_back(scene);
    }
    TestScene multi{"train_pbr", "000000", {}};
    for (int k = 0; k < kMultiImages; ++k) multi.images.push_back({1 + k % 5, 26 + k % 3, 47});
    for (int k = 0; k < kMultiMouseImages; ++k) multi.images.push_back({1 + k % 5, 50});
    d.scenes.push_back(multi);
    return d;
}

inline void write_test_scene(const std::string& root, const TestScene& scene) {
    const std::filesystem::path dir = std::filesystem::path(root) / scene.split / scene.name;
    std::filesystem::create_directories(dir);
    SceneGt gt;
    for (std::size_t im_id = 0; im_id < scene.images.size(); ++im_id)
        for (int obj_id : scene.images[im_id]) {
            SceneGtInstance instance;
            instance.obj_id = obj_id;
            instance.cam_from_model.t = Vec3(0, 0, 500);
            gt[int(im_id)].push_back(instance);
        }
    write_scene_gt((dir / "scene_gt.json").string(), gt);
}

inline void write_objects_json(const std::string& root, const TestDataset& d) {
    Json objects = Json::object();
    for (const auto& [id, name] : d.names)
        objects[std::to_string(id)] = {{"name", name}, {"category", d.categories.at(id)}};
    std::filesystem::create_directories(root);
    write_bop_json(root + "/objects.json", objects);
}

inline void write_test_dataset(const std::string& root, const TestDataset& d) {
    write_objects_json(root, d);
    for (const TestScene& scene : d.scenes) write_test_scene(root, scene);
}

}  // namespace ov9d::split_test
