// OV9D's evaluation splits on the dataset of splits_test_dataset.h, whose every count is known:
// each image in one split, the held-out instances and views by the numbers the issue gives,
// determinism, and splits.json's reader on good and broken files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "common/error_text.h"
#include "common/temp_dir.h"
#include "ov9d/shard/splits.h"
#include "splits_test_dataset.h"

namespace ov9d::split_test {
namespace {

using test::error_of;
using test::TempDir;

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The test dataset on disk, and its splits with the default settings (seed 0), made once.
struct Fixture {
    TempDir dir;
    TestDataset dataset = split_test_dataset();
    Splits splits;
    Fixture() {
        write_test_dataset(dir.path(), dataset);
        splits = make_splits(dir.path(), SplitSettings{});
    }
};
const Fixture& fixture() {
    static const Fixture f;
    return f;
}

// Per obj_id: how many images of each split show it.
std::map<int, std::array<int, kSplitCount>> images_per_object(const TestDataset& d,
                                                              const Splits& splits) {
    const SplitRule rule(splits);
    std::map<int, std::array<int, kSplitCount>> counts;
    for (const TestScene& scene : d.scenes)
        for (std::size_t im = 0; im < scene.images.size(); ++im) {
            const Split s = rule.split_of(scene.name, int(im), scene.images[im], d.categories);
            for (int obj_id : std::set<int>(scene.images[im].begin(), scene.images[im].end()))
                ++counts[obj_id][std::size_t(s)];
        }
    return counts;
}

std::set<int> held_out_ids(const Splits& splits) {
    std::set<int> ids;
    for (const HeldOutInstance& instance : splits.unseen_instances) ids.insert(instance.obj_id);
    return ids;
}

TEST(Splits, EveryImageIsInExactlyOneSplitAndTheCountsAgree) {
    const Fixture& f = fixture();
    const SplitRule rule(f.splits);
    std::array<int, kSplitCount> images{};
    std::array<std::set<int>, kSplitCount> objects;
    int total = 0;
    for (const TestScene& scene : f.dataset.scenes)
        for (std::size_t im = 0; im < scene.images.size(); ++im) {
            const int s =
                int(rule.split_of(scene.name, int(im), scene.images[im], f.dataset.categories));
            ++images[std::size_t(s)];
            objects[std::size_t(s)].insert(scene.images[im].begin(), scene.images[im].end());
            ++total;
        }
    EXPECT_EQ(total, 25 * 60 + 21 * 60 + 2 * 60 + 10 + 2 * 60 + kMultiImages + kMultiMouseImages);
    int sum = 0;
    for (int s = 0; s < kSplitCount; ++s) {
        EXPECT_EQ(f.splits.counts[std::size_t(s)].images, images[std::size_t(s)])
            << split_name(Split(s));
        EXPECT_EQ(f.splits.counts[std::size_t(s)].instances, int(objects[std::size_t(s)].size()))
            << split_name(Split(s));
        sum += f.splits.counts[std::size_t(s)].images;
    }
    EXPECT_EQ(sum, total);
    // A listed view is in no other split: the list holds only images rules 1 and 2 leave.
    std::map<std::string, const TestScene*> by_name;
    for (const TestScene& scene : f.dataset.scenes) by_name[scene.name] = &scene;
    int listed = 0;
    for (const auto& [scene, im_ids] : f.splits.unseen_views)
        for (int im : im_ids) {
            ++listed;
            EXPECT_EQ(rule.split_of(scene, im, by_name.at(scene)->images.at(std::size_t(im)),
                                    f.dataset.categories),
                      Split::UnseenView)
                << scene << " " << im;
        }
    EXPECT_EQ(listed, f.splits.counts[int(Split::UnseenView)].images);
}

TEST(Splits, UnseenCategoryImagesAreExactlyThoseShowingATestCategory) {
    const Fixture& f = fixture();
    const SplitRule rule(f.splits);
    int unseen = 0;
    for (const TestScene& scene : f.dataset.scenes)
        for (std::size_t im = 0; im < scene.images.size(); ++im) {
            const auto& objs = scene.images[im];
            const bool shows_mouse = std::any_of(objs.begin(), objs.end(), [&](int id) {
                return f.dataset.categories.at(id) == "mouse";
            });
            EXPECT_EQ(rule.split_of(scene.name, int(im), objs, f.dataset.categories) ==
                          Split::UnseenCategory,
                      shows_mouse)
                << scene.name << " " << im;
            unseen += shows_mouse;
        }
    EXPECT_EQ(unseen, 2 * 60 + kMultiMouseImages);
    EXPECT_EQ(f.splits.counts[int(Split::UnseenCategory)].images, unseen);
    // Both mice, and the cups shown with mouse 50 (cups 1–5).
    EXPECT_EQ(f.splits.counts[int(Split::UnseenCategory)].instances, 2 + 5);
}

TEST(Splits, TwoInstancesHeldOutPerCategoryWithMoreThanTheMinimum) {
    const Fixture& f = fixture();
    std::map<std::string, std::vector<int>> held;
    for (const HeldOutInstance& instance : f.splits.unseen_instances) {
        held[instance.category].push_back(instance.obj_id);
        EXPECT_EQ(instance.category, f.dataset.categories.at(instance.obj_id));
        EXPECT_EQ(instance.name, f.dataset.names.at(instance.obj_id));
    }
    ASSERT_EQ(held.size(), 2u);  // cup (25) and shoe (21); toy has 3, mouse is a test category
    ASSERT_EQ(held["cup"].size(), 2u);
    ASSERT_EQ(held["shoe"].size(), 2u);
    for (int id : held["cup"]) EXPECT_TRUE(id >= 1 && id <= 25) << id;
    for (int id : held["shoe"]) EXPECT_TRUE(id >= 26 && id <= 46) << id;
    EXPECT_TRUE(std::is_sorted(f.splits.unseen_instances.begin(), f.splits.unseen_instances.end(),
                               [](const auto& a, const auto& b) { return a.obj_id < b.obj_id; }));
    // Every image of a held-out object that shows no mouse is an unseen instance.
    const auto per_object = images_per_object(f.dataset, f.splits);
    for (int id : held_out_ids(f.splits)) {
        const auto& c = per_object.at(id);
        EXPECT_EQ(c[int(Split::Train)] + c[int(Split::UnseenView)], 0) << id;
        EXPECT_GE(c[int(Split::UnseenInstance)], 60) << id;
    }
    EXPECT_EQ(f.splits.counts[int(Split::UnseenInstance)].instances >= 4, true);

    // "More than": with a minimum of 21, shoe (21 objects) keeps all of its.
    SplitSettings settings;
    settings.min_instances = 21;
    const Splits strict = make_splits(f.dir.path(), settings);
    ASSERT_EQ(strict.unseen_instances.size(), 2u);
    for (const HeldOutInstance& instance : strict.unseen_instances)
        EXPECT_EQ(instance.category, "cup");
}

TEST(Splits, FiftyViewsPerKnownInstanceAndOneKeptInTrain) {
    const Fixture& f = fixture();
    const auto per_object = images_per_object(f.dataset, f.splits);
    const std::set<int> held = held_out_ids(f.splits);
    int known = 0;
    for (const auto& [id, category] : f.dataset.categories) {
        if (category == "mouse" || category == "bowl" || held.count(id)) continue;
        ++known;
        const auto& c = per_object.at(id);
        if (id == kFewViewsObject) {  // 10 images: 9 held out, one kept in train
            EXPECT_EQ(c[int(Split::UnseenView)], 9);
            EXPECT_EQ(c[int(Split::Train)], 1);
        } else if (!in_multi_scene(id)) {
            EXPECT_EQ(c[int(Split::UnseenView)], 50) << id;
            EXPECT_EQ(c[int(Split::Train)], 10) << id;
        } else {  // multi-object images held out for another instance count for this one too
            EXPECT_GE(c[int(Split::UnseenView)], 50) << id;
            EXPECT_GE(c[int(Split::Train)], 1) << id;
        }
    }
    EXPECT_EQ(known, 25 + 21 + 3 - 4);
    EXPECT_EQ(f.splits.instances_short_of_views, std::vector<int>{kFewViewsObject});
    EXPECT_EQ(f.splits.counts[int(Split::Train)].instances, known);
    EXPECT_EQ(f.splits.counts[int(Split::UnseenView)].instances, known);
    for (const auto& [scene, im_ids] : f.splits.unseen_views)
        EXPECT_TRUE(std::is_sorted(im_ids.begin(), im_ids.end())) << scene;
}

TEST(Splits, SameSeedSameBytesOtherSeedOtherChoice) {
    const Fixture& f = fixture();
    TempDir out;
    write_splits_json(out / "a.json", f.splits);
    write_splits_json(out / "b.json", make_splits(f.dir.path(), SplitSettings{}));
    EXPECT_EQ(read_bytes(out / "a.json"), read_bytes(out / "b.json"));
    EXPECT_EQ(read_bytes(out / "a.json"), dump_splits_json(f.splits));

    SplitSettings other;
    other.seed = 1;
    const Splits reseeded = make_splits(f.dir.path(), other);
    write_splits_json(out / "c.json", reseeded);
    EXPECT_NE(read_bytes(out / "a.json"), read_bytes(out / "c.json"));
    EXPECT_NE(reseeded.unseen_views, f.splits.unseen_views);
    // The held-out instances move with the seed too: 300 choices of cups, so ten seeds give
    // more than one.
    std::set<std::set<int>> choices;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        SplitSettings s;
        s.seed = seed;
        choices.insert(held_out_ids(make_splits(f.dir.path(), s)));
    }
    EXPECT_GT(choices.size(), 1u);
}

TEST(Splits, AbsentCategoriesAreReportedInRequestOrder) {
    const Fixture& f = fixture();
    EXPECT_EQ(f.splits.settings.test_categories, ov9d_test_categories());
    // bowl is listed in objects.json, but no image shows it.
    EXPECT_EQ(f.splits.absent_categories,
              (std::vector<std::string>{"bowl", "bumbag", "dumpling", "facial_cream", "handbag",
                                        "litchi", "pineapple", "teddy_bear", "toy_truck"}));
    SplitSettings settings;
    settings.test_categories = {"toy", "zebra", "zebra", "mouse"};
    const Splits s = make_splits(f.dir.path(), settings);
    EXPECT_EQ(s.absent_categories, std::vector<std::string>{"zebra"});
    // The toys (60, 60, 10 images, and 47 in every first multi-object image) and the mice.
    EXPECT_EQ(s.counts[int(Split::UnseenCategory)].images,
              (2 * 60 + 10) + 2 * 60 + kMultiImages + kMultiMouseImages);
}

TEST(Splits, DuplicateSceneNamesAcrossFoldersAreAnError) {
    TempDir dir;
    TestDataset d = split_test_dataset();
    d.scenes.resize(2);
    d.scenes.push_back(d.scenes[0]);
    d.scenes.back().split = "val";
    write_test_dataset(dir.path(), d);
    EXPECT_EQ(error_of([&] { make_splits(dir.path(), SplitSettings{}); }),
              dir.path() +
                  ": scene 'cup_001_000' is in two folders, train/cup_001_000 and "
                  "val/cup_001_000: splits and shards name images by scene, so rename one");
}

TEST(Splits, BadDatasetsAreErrorsNamingTheFile) {
    EXPECT_EQ(error_of([] { make_splits("/nonexistent/ds", SplitSettings{}); }),
              "/nonexistent/ds: does not exist");
    TempDir dir;
    TestDataset d = split_test_dataset();
    d.scenes.resize(1);
    for (const TestScene& scene : d.scenes) write_test_scene(dir.path(), scene);
    EXPECT_EQ(error_of([&] { make_splits(dir.path(), SplitSettings{}); }),
              dir / "objects.json: is missing or empty: splits need each object's category");
    d.names.erase(1);
    d.categories.erase(1);
    write_objects_json(dir.path(), d);
    EXPECT_EQ(error_of([&] { make_splits(dir.path(), SplitSettings{}); }),
              dir /
                  "train/cup_001_000/scene_gt.json: im 0 shows obj_id 1, which objects.json "
                  "does not list");
    SplitSettings settings;
    settings.instances_per_category = 21;
    EXPECT_EQ(error_of([&] { make_splits(dir.path(), settings); }),
              "instances per category is 21, expected 0 to the minimum instance count (20), so "
              "that every known category keeps a training instance");
}

TEST(Splits, RulePrecedenceCategoryThenInstanceThenView) {
    Splits splits;
    splits.settings.test_categories = {"mouse"};
    splits.unseen_instances = {{7, "cup_007", "cup"}};
    splits.unseen_views = {{"000001", {3, 5}}};
    const SplitRule rule(splits);
    const std::map<int, std::string> categories = {{7, "cup"}, {8, "cup"}, {9, "mouse"}};
    EXPECT_EQ(rule.split_of("000001", 3, {7, 9}, categories), Split::UnseenCategory);
    EXPECT_EQ(rule.split_of("000001", 3, {8, 7}, categories), Split::UnseenInstance);
    EXPECT_EQ(rule.split_of("000001", 3, {8}, categories), Split::UnseenView);
    EXPECT_EQ(rule.split_of("000001", 4, {8}, categories), Split::Train);
    EXPECT_EQ(rule.split_of("000002", 3, {8}, categories), Split::Train);
    EXPECT_EQ(rule.split_of("000001", 4, {}, categories), Split::Train);
    EXPECT_EQ(rule.split_of("000001", 4, {42}, categories), Split::Train);  // not in objects.json
}

TEST(Splits, SplitNames) {
    EXPECT_EQ(split_names(), "train, test_unseen_category, test_unseen_instance, test_unseen_view");
    for (int s = 0; s < kSplitCount; ++s) {
        EXPECT_TRUE(is_split_name(split_name(Split(s))));
        EXPECT_EQ(split_from_name(split_name(Split(s))), Split(s));
    }
    EXPECT_FALSE(is_split_name("test"));
    EXPECT_EQ(error_of([] { split_from_name("val"); }),
              "'val' is not a split (train, test_unseen_category, test_unseen_instance, "
              "test_unseen_view)");
}

TEST(Splits, FileRoundTripsAndReadsAsAPersonWould) {
    const Fixture& f = fixture();
    TempDir out;
    const std::string path = out / "splits.json";
    write_splits_json(path, f.splits);
    const Splits back = read_splits_json(path);
    EXPECT_EQ(back.settings.test_categories, f.splits.settings.test_categories);
    EXPECT_EQ(back.settings.seed, f.splits.settings.seed);
    EXPECT_EQ(back.settings.min_instances, 20);
    EXPECT_EQ(back.settings.instances_per_category, 2);
    EXPECT_EQ(back.settings.views_per_instance, 50);
    EXPECT_EQ(back.absent_categories, f.splits.absent_categories);
    ASSERT_EQ(back.unseen_instances.size(), f.splits.unseen_instances.size());
    for (std::size_t i = 0; i < back.unseen_instances.size(); ++i) {
        EXPECT_EQ(back.unseen_instances[i].obj_id, f.splits.unseen_instances[i].obj_id);
        EXPECT_EQ(back.unseen_instances[i].name, f.splits.unseen_instances[i].name);
        EXPECT_EQ(back.unseen_instances[i].category, f.splits.unseen_instances[i].category);
    }
    EXPECT_EQ(back.unseen_views, f.splits.unseen_views);
    EXPECT_EQ(back.instances_short_of_views, f.splits.instances_short_of_views);
    for (int s = 0; s < kSplitCount; ++s) {
        EXPECT_EQ(back.counts[std::size_t(s)].images, f.splits.counts[std::size_t(s)].images);
        EXPECT_EQ(back.counts[std::size_t(s)].instances, f.splits.counts[std::size_t(s)].instances);
    }
    EXPECT_EQ(dump_splits_json(back), read_bytes(path));

    const std::string text = read_bytes(path);
    EXPECT_EQ(text.rfind("{\n  \"absent_categories\": [\n    \"bowl\",\n", 0), 0u) << text;
    EXPECT_NE(text.find("\n  \"format\": \"ov9d-splits-1\",\n"), std::string::npos);
    EXPECT_NE(text.find("\n  \"seed\": 0,\n"), std::string::npos);
    EXPECT_NE(text.find("\n  \"instances_short_of_views\": [\n    49\n  ],\n"), std::string::npos);
    EXPECT_NE(text.find("\n    \"test_unseen_category\": {\"images\": 125, \"instances\": 7},\n"),
              std::string::npos)
        << text.substr(0, 2000);
    EXPECT_NE(text.find("\n  \"rule\": \"an image is test_unseen_category if"), std::string::npos);
}

// Writes the good file with one change and returns what reading it throws.
std::string error_after(const std::string& path, const std::function<void(Json&)>& edit) {
    Json json = parse_json(read_bytes(path), path);
    edit(json);
    std::ofstream(path + ".bad", std::ios::binary) << json.dump();
    return error_of([&] { read_splits_json(path + ".bad"); });
}

TEST(Splits, MalformedFilesAreErrorsNamingTheFile) {
    const Fixture& f = fixture();
    TempDir out;
    const std::string good = out / "splits.json";
    write_splits_json(good, f.splits);
    const std::string bad = good + ".bad";
    EXPECT_EQ(error_after(good, [](Json& j) { j["seed"] = "zero"; }),
              bad + ": seed is a string, expected a non-negative integer");
    EXPECT_EQ(error_after(good, [](Json& j) { j["sed"] = 1; }),
              bad + ": unknown key 'sed' (did you mean 'seed'?)");
    EXPECT_EQ(error_after(good, [](Json& j) { j["counts"]["validation"] = j["counts"]["train"]; }),
              bad +
                  ": counts.validation is not a split name (train, test_unseen_category, "
                  "test_unseen_instance, test_unseen_view)");
    EXPECT_EQ(error_after(good, [](Json& j) { j["counts"].erase("train"); }),
              bad + ": missing counts.train.images");
    EXPECT_EQ(error_after(good, [](Json& j) { j["format"] = "ov9d-splits-2"; }),
              bad + ": format is 'ov9d-splits-2', expected 'ov9d-splits-1'");
    EXPECT_EQ(error_after(good,
                          [](Json& j) {
                              j["unseen_views"]["000000"] = {5, 3};
                          }),
              bad +
                  ": unseen_views.000000[1] is 3, not above the one before it (5): the list "
                  "must be ascending");
    EXPECT_EQ(error_after(good, [](Json& j) { j["unseen_instances"][0]["obj_id"] = "x"; }),
              bad + ": unseen_instances[0].obj_id is a string, expected an integer");
    EXPECT_EQ(error_after(good, [](Json& j) { j["test_categories"][2] = 3; }),
              bad + ": test_categories[2] is a number, expected a category name");
    EXPECT_EQ(error_after(good, [](Json& j) { j.erase("unseen_views"); }),
              bad + ": missing unseen_views");
    EXPECT_EQ(error_after(good, [](Json& j) { j["instances_per_category"] = 21; }),
              bad +
                  ": instances per category is 21, expected 0 to the minimum instance count "
                  "(20), so that every known category keeps a training instance");
    EXPECT_EQ(error_after(good, [](Json& j) { j = Json::array(); }),
              bad + ": is an array, expected an object");

    const std::string text = read_bytes(good);
    std::ofstream(bad, std::ios::binary) << text.substr(0, text.size() / 2);
    const std::string truncated = error_of([&] { read_splits_json(bad); });
    EXPECT_EQ(truncated.rfind(bad + ": ", 0), 0u) << truncated;
    EXPECT_EQ(error_of([&] { read_splits_json(out / "none.json"); }).rfind(out / "none.json", 0),
              0u);
}

}  // namespace
}  // namespace ov9d::split_test
