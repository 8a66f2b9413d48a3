#include "ov9d/shard/splits.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <set>
#include <utility>

#include <tbb/parallel_for.h>

#include "ov9d/core/error.h"
#include "ov9d/core/rng.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/io/objects_json.h"

namespace ov9d {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSplitNames[kSplitCount] = {"train", "test_unseen_category",
                                                  "test_unseen_instance", "test_unseen_view"};

// Every image of a dataset and the distinct obj_ids it shows, flat: 5.4M images of OO3D-9D
// fit in ~100 MB this way.
struct DatasetImages {
    std::vector<std::string> scenes;  // by name
    std::vector<int> scene_of, im_id;
    std::vector<std::size_t> first_obj{0};  // image i shows obj_ids[first_obj[i] … first_obj[i+1])
    std::vector<int> obj_ids;

    std::size_t size() const { return im_id.size(); }
    std::vector<int> objects_of(std::size_t i) const {
        return {obj_ids.begin() + long(first_obj[i]), obj_ids.begin() + long(first_obj[i + 1])};
    }
};

// What rules 1 and 2 make of an image, and whether it was later held out as a view.
enum class ImageState : std::uint8_t { UnseenCategory, UnseenInstance, Open, UnseenView };

struct SceneFolder {
    std::string split, name;
};

// Scene folders sorted by name, so that candidates follow names, not the folders they sit in.
std::vector<SceneFolder> scene_folders(const std::string& root) {
    std::error_code ec;
    if (!fs::exists(root, ec)) throw Error(root, "does not exist");
    if (!fs::is_directory(root, ec)) throw Error(root, "is not a folder");
    std::vector<SceneFolder> scenes;
    for (auto& [split, name] : list_scene_dirs(root)) scenes.push_back({split, name});
    if (scenes.empty())
        throw Error(root,
                    "not a BOP dataset: no <scene>/scene_gt.json or <split>/<scene>/scene_gt.json "
                    "below it");
    std::stable_sort(scenes.begin(), scenes.end(),
                     [](const SceneFolder& a, const SceneFolder& b) { return a.name < b.name; });
    for (std::size_t i = 1; i < scenes.size(); ++i)
        if (scenes[i].name == scenes[i - 1].name) {
            const auto folder = [](const SceneFolder& s) {
                return (s.split.empty() ? "" : s.split + "/") + s.name;
            };
            throw Error(root, "scene '" + scenes[i].name + "' is in two folders, " +
                                  folder(scenes[i - 1]) + " and " + folder(scenes[i]) +
                                  ": splits and shards name images by scene, so rename one");
        }
    return scenes;
}

// One scene's images and the distinct obj_ids each shows; the poses are dropped as soon as
// read, so that all scenes' fit in memory at once.
struct SceneImages {
    std::vector<int> im_ids;
    std::vector<std::size_t> object_counts;  // per image
    std::vector<int> obj_ids;                // image after image
};

SceneImages read_scene_images(const DatasetLayout& layout, const SceneFolder& scene,
                              const std::map<int, std::string>& categories) {
    const std::string path = layout.scene_file(scene.split, scene.name, "scene_gt.json");
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw Error(layout.scene_dir(scene.split, scene.name),
                    "has no scene_gt.json: splits need the objects each image shows");
    SceneImages images;
    for (const auto& [im_id, instances] : read_scene_gt(path)) {
        std::set<int> shown;
        for (const SceneGtInstance& instance : instances) shown.insert(instance.obj_id);
        for (int obj_id : shown)
            if (!categories.count(obj_id))
                throw Error(path, "im " + std::to_string(im_id) + " shows obj_id " +
                                      std::to_string(obj_id) +
                                      ", which objects.json does not list");
        images.im_ids.push_back(im_id);
        images.object_counts.push_back(shown.size());
        images.obj_ids.insert(images.obj_ids.end(), shown.begin(), shown.end());
    }
    return images;
}

// Scenes read in parallel; the first failing scene (in name order) throws, so the message does
// not depend on thread timing.
DatasetImages read_images(const std::string& root, const std::vector<SceneFolder>& scenes,
                          const std::map<int, std::string>& categories) {
    DatasetLayout layout;
    layout.root = root;
    std::vector<SceneImages> per_scene(scenes.size());
    std::vector<std::exception_ptr> errors(scenes.size());
    tbb::parallel_for(std::size_t(0), scenes.size(), [&](std::size_t i) {
        try {
            per_scene[i] = read_scene_images(layout, scenes[i], categories);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    });
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);

    DatasetImages images;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        images.scenes.push_back(scenes[s].name);
        SceneImages& scene = per_scene[s];
        images.obj_ids.insert(images.obj_ids.end(), scene.obj_ids.begin(), scene.obj_ids.end());
        for (std::size_t k = 0; k < scene.im_ids.size(); ++k) {
            images.scene_of.push_back(int(s));
            images.im_id.push_back(scene.im_ids[k]);
            images.first_obj.push_back(images.first_obj.back() + scene.object_counts[k]);
        }
        scene = SceneImages();
    }
    return images;
}

// obj_id → objects.json's "name", where it has one (for people reading splits.json).
std::map<int, std::string> read_object_names(const std::string& root) {
    DatasetLayout layout;
    layout.root = root;
    const Json objects = read_json(layout.objects_json());
    std::map<int, std::string> names;
    for (const auto& [key, entry] : objects.items())
        if (entry.is_object() && entry.contains("name") && entry["name"].is_string())
            names[std::stoi(key)] = entry["name"].get<std::string>();
    return names;
}

// Forward Fisher–Yates, one step at a time: the first k visited are the first k of the full
// seeded permutation, so stopping early costs nothing and changes nothing. Stops when `visit`
// returns false.
template <class T, class Visit>
void visit_shuffled(std::vector<T> items, Rng rng, Visit visit) {
    const std::size_t n = items.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::swap(items[i], items[i + rng.below(std::uint32_t(n - i))]);
        if (!visit(items[i])) return;
    }
}

}  // namespace

const char* split_name(Split split) {
    return kSplitNames[int(split)];
}

bool is_split_name(const std::string& name) {
    return std::find(std::begin(kSplitNames), std::end(kSplitNames), name) != std::end(kSplitNames);
}

Split split_from_name(const std::string& name) {
    for (int s = 0; s < kSplitCount; ++s)
        if (name == kSplitNames[s]) return Split(s);
    throw Error("", "'" + name + "' is not a split (" + split_names() + ")");
}

std::string split_names() {
    std::string names;
    for (const char* name : kSplitNames) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
}

std::vector<std::string> ov9d_test_categories() {
    return {"bowl",   "bumbag", "dumpling",  "facial_cream", "handbag",
            "litchi", "mouse",  "pineapple", "teddy_bear",   "toy_truck"};
}

void check_split_settings(const SplitSettings& settings, const std::string& source) {
    for (const std::string& category : settings.test_categories)
        if (category.empty()) throw Error(source, "a test category has an empty name");
    if (settings.min_instances < 0)
        throw Error(source, "the minimum instance count is " +
                                std::to_string(settings.min_instances) + ", expected 0 or more");
    if (settings.instances_per_category < 0 ||
        settings.instances_per_category > settings.min_instances)
        throw Error(source, "instances per category is " +
                                std::to_string(settings.instances_per_category) +
                                ", expected 0 to the minimum instance count (" +
                                std::to_string(settings.min_instances) +
                                "), so that every known category keeps a training instance");
    if (settings.views_per_instance < 0)
        throw Error(source, "views per instance is " + std::to_string(settings.views_per_instance) +
                                ", expected 0 or more");
}

SplitRule::SplitRule(const Splits& splits)
    : test_categories_(splits.settings.test_categories.begin(),
                       splits.settings.test_categories.end()) {
    for (const HeldOutInstance& instance : splits.unseen_instances)
        unseen_instances_.insert(instance.obj_id);
    for (const auto& [scene, im_ids] : splits.unseen_views)
        unseen_views_[scene].insert(im_ids.begin(), im_ids.end());
}

Split SplitRule::split_of(const std::string& scene, int im_id, const std::vector<int>& obj_ids,
                          const std::map<int, std::string>& categories) const {
    for (int obj_id : obj_ids) {
        const auto it = categories.find(obj_id);
        if (it != categories.end() && test_categories_.count(it->second))
            return Split::UnseenCategory;
    }
    for (int obj_id : obj_ids)
        if (unseen_instances_.count(obj_id)) return Split::UnseenInstance;
    const auto views = unseen_views_.find(scene);
    if (views != unseen_views_.end() && views->second.count(im_id)) return Split::UnseenView;
    return Split::Train;
}

namespace {

// Rule 2's objects: instances_per_category of each large known category.
std::vector<HeldOutInstance> choose_unseen_instances(
    const std::map<std::string, std::set<int>>& instances_of, const SplitSettings& settings,
    const std::map<int, std::string>& names) {
    const std::set<std::string> test(settings.test_categories.begin(),
                                     settings.test_categories.end());
    std::vector<HeldOutInstance> chosen;
    for (const auto& entry : instances_of) {
        // Named copies: C++17 lambdas cannot capture structured bindings (clang refuses).
        const std::string& category = entry.first;
        const std::set<int>& obj_ids = entry.second;
        if (test.count(category) || int(obj_ids.size()) <= settings.min_instances) continue;
        int left = settings.instances_per_category;
        if (left == 0) continue;
        visit_shuffled(
            std::vector<int>(obj_ids.begin(), obj_ids.end()),
            Rng(settings.seed, RngPurpose::SplitInstances, string_key(category)), [&](int obj_id) {
                const auto name = names.find(obj_id);
                chosen.push_back({obj_id, name == names.end() ? "" : name->second, category});
                return --left > 0;
            });
    }
    std::sort(chosen.begin(), chosen.end(), [](const HeldOutInstance& a, const HeldOutInstance& b) {
        return a.obj_id < b.obj_id;
    });
    return chosen;
}

// Rules 1 and 2 applied to every image.
std::vector<ImageState> first_rules(const DatasetImages& images, const Splits& splits,
                                    const std::map<int, std::string>& categories) {
    const std::set<std::string> test(splits.settings.test_categories.begin(),
                                     splits.settings.test_categories.end());
    std::set<int> held;
    for (const HeldOutInstance& instance : splits.unseen_instances) held.insert(instance.obj_id);
    std::vector<ImageState> states(images.size(), ImageState::Open);
    for (std::size_t i = 0; i < images.size(); ++i) {
        const std::vector<int> objs = images.objects_of(i);
        if (std::any_of(objs.begin(), objs.end(),
                        [&](int id) { return test.count(categories.at(id)) > 0; }))
            states[i] = ImageState::UnseenCategory;
        else if (std::any_of(objs.begin(), objs.end(), [&](int id) { return held.count(id) > 0; }))
            states[i] = ImageState::UnseenInstance;
    }
    return states;
}

struct InstanceViews {
    std::vector<std::size_t> images;  // open images showing it, in (scene, im_id) order
    int train_left = 0;               // of those, the ones not held out
    int held_out = 0;
};

// Rule 3's images (see the header for the procedure); returns the instances short of views.
std::vector<int> choose_unseen_views(const DatasetImages& images, std::vector<ImageState>* states,
                                     std::map<int, InstanceViews>* instances,
                                     const SplitSettings& settings) {
    for (std::size_t i = 0; i < images.size(); ++i)
        if ((*states)[i] == ImageState::Open)
            for (int obj_id : images.objects_of(i)) {
                InstanceViews& views = (*instances)[obj_id];
                views.images.push_back(i);
                ++views.train_left;
            }
    // Taking an image must leave each instance it shows a train image.
    const auto can_hold_out = [&](std::size_t i) {
        const std::vector<int> objs = images.objects_of(i);
        return std::all_of(objs.begin(), objs.end(),
                           [&](int id) { return instances->at(id).train_left > 1; });
    };
    for (auto& [obj_id, views] : *instances) {
        int need = settings.views_per_instance - views.held_out;
        if (need <= 0) continue;
        std::vector<std::size_t> candidates;
        for (std::size_t i : views.images)
            if ((*states)[i] == ImageState::Open) candidates.push_back(i);
        visit_shuffled(candidates,
                       Rng(settings.seed, RngPurpose::SplitViews, std::uint64_t(obj_id)),
                       [&](std::size_t i) {
                           if (!can_hold_out(i)) return true;
                           (*states)[i] = ImageState::UnseenView;
                           for (int id : images.objects_of(i)) {
                               --instances->at(id).train_left;
                               ++instances->at(id).held_out;
                           }
                           return --need > 0;
                       });
    }
    std::vector<int> short_of_views;
    for (const auto& [obj_id, views] : *instances)
        if (views.held_out < settings.views_per_instance) short_of_views.push_back(obj_id);
    return short_of_views;
}

// Images and distinct objects per split, by the same rule `ov9d shard` applies.
void count_splits(const DatasetImages& images, const std::map<int, std::string>& categories,
                  Splits* splits) {
    const SplitRule rule(*splits);
    std::array<std::set<int>, kSplitCount> objects;
    for (std::size_t i = 0; i < images.size(); ++i) {
        const std::vector<int> objs = images.objects_of(i);
        const int s = int(rule.split_of(images.scenes[std::size_t(images.scene_of[i])],
                                        images.im_id[i], objs, categories));
        ++splits->counts[std::size_t(s)].images;
        objects[std::size_t(s)].insert(objs.begin(), objs.end());
    }
    for (int s = 0; s < kSplitCount; ++s)
        splits->counts[std::size_t(s)].instances = int(objects[std::size_t(s)].size());
}

}  // namespace

Splits make_splits(const std::string& dataset_root, const SplitSettings& settings) {
    check_split_settings(settings, "");
    const std::vector<SceneFolder> scenes = scene_folders(dataset_root);
    const std::map<int, std::string> categories = read_object_categories(dataset_root);
    DatasetLayout layout;
    layout.root = dataset_root;
    if (categories.empty())
        throw Error(layout.objects_json(),
                    "is missing or empty: splits need each object's category");
    const DatasetImages images = read_images(dataset_root, scenes, categories);

    std::map<std::string, std::set<int>> instances_of;  // category → objects some image shows
    for (int obj_id : images.obj_ids) instances_of[categories.at(obj_id)].insert(obj_id);

    Splits splits;
    splits.settings = settings;
    for (const std::string& category : settings.test_categories)
        if (!instances_of.count(category) &&
            std::find(splits.absent_categories.begin(), splits.absent_categories.end(), category) ==
                splits.absent_categories.end())
            splits.absent_categories.push_back(category);
    splits.unseen_instances =
        choose_unseen_instances(instances_of, settings, read_object_names(dataset_root));

    std::vector<ImageState> states = first_rules(images, splits, categories);
    // Every known, not held-out instance, even one that no open image shows (multi-object
    // scenes): it is short of views.
    std::map<int, InstanceViews> known;
    const SplitRule rule(splits);
    for (const auto& [category, obj_ids] : instances_of)
        for (int obj_id : obj_ids)
            if (rule.split_of("", -1, {obj_id}, categories) == Split::Train) known[obj_id];
    splits.instances_short_of_views = choose_unseen_views(images, &states, &known, settings);

    for (std::size_t i = 0; i < images.size(); ++i)
        if (states[i] == ImageState::UnseenView)
            splits.unseen_views[images.scenes[std::size_t(images.scene_of[i])]].push_back(
                images.im_id[i]);  // ascending: images are in im_id order within a scene
    count_splits(images, categories, &splits);
    return splits;
}

}  // namespace ov9d
