// OV9D's evaluation splits of a dataset (the paper's unseen categories, unseen instances and
// unseen views; everything else is train), as compact rules rather than a list of images, so
// splits.json stays small for millions of images and `ov9d shard` keeps it in memory.
//
// An image's split, from the obj_ids of its scene_gt.json instances, first match wins:
//   1. test_unseen_category: an instance's category (objects.json) is a test category;
//   2. test_unseen_instance: an instance is a held-out object;
//   3. test_unseen_view: the image is listed in unseen_views;
//   4. train.
// This works for single-object scenes (one instance per image) and multi-object scenes alike.
//
// "Instance" here means an object (an obj_id), as in the paper. A category's instances are the
// objects of it that some image shows (scene_gt.json), not every object objects.json lists:
// an object never seen cannot be held out, and a category is "in the dataset" only when an
// image shows one of its objects.
//
// Held-out instances: for each known category (not a test one), in name order, with more than
// min_instances instances, instances_per_category of its sorted obj_ids, by a seeded shuffle
// keyed (seed, SplitInstances, FNV-1a of the category).
//
// Held-out views: for each known, not held-out instance in obj_id order, the images showing it
// that rules 1 and 2 leave are shuffled, keyed (seed, SplitViews, obj_id), and taken in that
// order until views_per_instance of its images are held out (images held out for an instance
// before it, in multi-object scenes, count). An image is never taken when that would leave an
// instance it shows without a train image: every instance keeps at least one image in train,
// so the network sees each known object. Instances that end with fewer than views_per_instance
// held-out views are reported (instances_short_of_views).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace ov9d {

enum class Split { Train, UnseenCategory, UnseenInstance, UnseenView };
constexpr int kSplitCount = 4;

// "train", "test_unseen_category", "test_unseen_instance", "test_unseen_view".
const char* split_name(Split split);
bool is_split_name(const std::string& name);
// The split of a name is_split_name accepts; throws ov9d::Error (file "") otherwise.
Split split_from_name(const std::string& name);
// The four names, comma separated, for messages and help.
std::string split_names();

// OV9D's ten unseen categories: bowl, bumbag, dumpling, facial_cream, handbag, litchi, mouse,
// pineapple, teddy_bear, toy_truck.
std::vector<std::string> ov9d_test_categories();

struct SplitSettings {
    std::vector<std::string> test_categories = ov9d_test_categories();  // as requested
    int min_instances = 20;  // a category needs more than this many to lose any
    int instances_per_category = 2;
    int views_per_instance = 50;
    std::uint64_t seed = 0;
};

// Throws ov9d::Error naming `source` unless the counts are non-negative, instances_per_category
// is at most min_instances (so a category that loses some keeps one) and no test category is "".
void check_split_settings(const SplitSettings& settings, const std::string& source);

struct HeldOutInstance {
    int obj_id = 0;
    std::string name;  // objects.json's, "" when it has none
    std::string category;
};

struct SplitCounts {
    int images = 0;
    int instances = 0;  // distinct objects some image of the split shows
};

// What splits.json holds.
struct Splits {
    SplitSettings settings;
    std::vector<std::string> absent_categories;            // requested, shown by no image
    std::vector<HeldOutInstance> unseen_instances;         // by obj_id
    std::map<std::string, std::vector<int>> unseen_views;  // scene → im_ids, ascending
    std::vector<int> instances_short_of_views;             // obj_ids, ascending
    std::array<SplitCounts, kSplitCount> counts{};         // by Split
};

// The rule above, ready for millions of look-ups (hash sets of what `splits` holds out). Needs
// only an image's obj_ids, not its scene's files.
class SplitRule {
  public:
    explicit SplitRule(const Splits& splits);
    // `categories`: obj_id → category (read_object_categories); an obj_id it lacks is of no
    // test category.
    Split split_of(const std::string& scene, int im_id, const std::vector<int>& obj_ids,
                   const std::map<int, std::string>& categories) const;

  private:
    std::unordered_set<std::string> test_categories_;
    std::unordered_set<int> unseen_instances_;
    std::unordered_map<std::string, std::unordered_set<int>> unseen_views_;
};

// Reads objects.json and every scene's scene_gt.json below `dataset_root`. Throws ov9d::Error
// when the dataset is missing or has no scene, a scene has no scene_gt.json, objects.json is
// missing or lacks an object an image shows, two split folders hold scenes of the same name
// (shards key images by scene name), or the settings are out of range.
Splits make_splits(const std::string& dataset_root, const SplitSettings& settings);

// splits.json (format "ov9d-splits-1"): keys sorted, each top-level list or object one element
// a line, the same bytes for the same splits. The reader checks every field and rejects unknown
// keys, throwing ov9d::Error naming the file.
void write_splits_json(const std::string& path, const Splits& splits);
std::string dump_splits_json(const Splits& splits);
Splits read_splits_json(const std::string& path);

}  // namespace ov9d
