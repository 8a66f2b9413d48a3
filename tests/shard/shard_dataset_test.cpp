// `ov9d shard` on real rendered datasets: what Python's tarfile reads back equals the dataset's
// own files, masks decode to its PNGs, limits hold, bytes repeat, and the splits select.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "../cli/file_tree.h"
#include "../cli/run_cli.h"
#include "../common/error_text.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/dataset.h"
#include "ov9d/io/dataset_layout.h"
#include "ov9d/shard/shard_dataset.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/splits.h"
#include "shard_fixture.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

using test::all_shard_members;
using test::shard_files;

ShardSettings settings_for(const std::string& dataset, const std::string& out) {
    ShardSettings s;
    s.dataset = dataset;
    s.out = out;
    return s;
}

// Runs tests/shard/read_shards.py with Debian's python3; returns its JSON summary.
Json read_with_python(const std::string& shards, const std::string& out) {
    const std::string script = std::string(OV9D_SOURCE_DIR) + "/tests/shard/read_shards.py";
    const std::string summary = out + ".json";
    const std::string command =
        "/usr/bin/python3 " + script + " " + shards + " " + out + " > " + summary;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return read_json(summary);
}

MaskImage read_pgm(const std::string& path) {
    const std::string bytes = test::read_bytes(path);
    int w = 0, h = 0, max = 0, header = 0;
    EXPECT_EQ(std::sscanf(bytes.c_str(), "P5\n%d %d\n%d\n%n", &w, &h, &max, &header), 3) << path;
    MaskImage m;
    m.width = w;
    m.height = h;
    m.pixels.assign(bytes.begin() + header, bytes.end());
    return m;
}

TEST(ShardDataset, PythonReadsTheDatasetsOwnFilesAndMasks) {
    const std::string dataset = test::single_dataset();
    const std::string out = test::make_temp_dir("shards");
    const ShardReport report = shard_dataset(settings_for(dataset, out + "/shards"));
    EXPECT_EQ(report.samples, 24);
    EXPECT_EQ(report.shards, 1);
    const Json summary = read_with_python(out + "/shards", out + "/py");
    EXPECT_EQ(summary["samples"], 24);
    EXPECT_EQ(summary["members"], 24 * 9);  // rgb, depth, nocs, 2 masks, 4 JSON

    DatasetLayout layout;
    layout.root = dataset;
    int masks = 0;
    for (const auto& [split, scene] : list_scene_dirs(dataset)) {
        const SceneGt gt = read_scene_gt(layout.scene_file(split, scene, "scene_gt.json"));
        for (const auto& [im_id, instances] : gt) {
            const std::string key = out + "/py/" + scene + "_" + bop_image_stem(im_id);
            const std::string rgb = find_rgb_path(layout, split, scene, im_id);
            ASSERT_EQ(fs::path(rgb).extension(), ".png");
            // Byte for byte (EXPECT_TRUE: a mismatch would print megabytes).
            EXPECT_TRUE(test::read_bytes(key + ".rgb.png") == test::read_bytes(rgb)) << key;
            EXPECT_TRUE(test::read_bytes(key + ".depth.png") ==
                        test::read_bytes(layout.depth_path(split, scene, im_id)))
                << key;
            EXPECT_TRUE(test::read_bytes(key + ".nocs.png") ==
                        test::read_bytes(layout.nocs_path(split, scene, im_id)))
                << key;
            for (size_t g = 0; g < instances.size(); ++g)
                for (const char* folder : {"mask", "mask_visib"}) {
                    const MaskImage png =
                        read_mask_png(layout.mask_path(split, scene, folder, im_id, int(g)));
                    const MaskImage decoded =
                        read_pgm(key + "." + folder + "." + std::to_string(g) + ".pgm");
                    EXPECT_EQ(decoded.width, png.width);
                    EXPECT_TRUE(decoded.pixels == png.pixels) << key << " " << folder;
                    ++masks;
                }
        }
    }
    EXPECT_EQ(masks, 48);
}

TEST(ShardDataset, MembersAreAdjacentInTheFixedOrderAndKeyToShardIsComplete) {
    const std::string out = test::make_temp_dir("shards");
    ShardSettings s = settings_for(test::single_dataset(), out);
    s.max_count = 5;
    shard_dataset(s);
    const Json key_to_shard = read_json(key_to_shard_path(out));
    std::vector<std::string> order;
    std::map<std::string, int> shard_of;
    std::string last_key;
    size_t position = 0;
    for (const test::ShardMemberRecord& r : all_shard_members(out)) {
        const std::string key = r.member.name.substr(0, r.member.name.find('.'));
        const std::string suffix = r.member.name.substr(key.size() + 1);
        if (key != last_key) {
            ASSERT_EQ(shard_of.count(key), 0u) << key << " appears twice";
            shard_of[key] = r.shard;
            last_key = key;
            position = 0;
        }
        // Suffixes follow kSampleSuffixOrder ("rgb" standing for rgb.<ext>).
        const std::string kind = suffix.rfind("rgb.", 0) == 0 ? "rgb" : suffix;
        ASSERT_LT(position, kSampleSuffixOrder.size());
        EXPECT_EQ(kind, kSampleSuffixOrder[position]) << r.member.name;
        ++position;
        EXPECT_EQ(r.shard, shard_of[key]);
    }
    EXPECT_EQ(shard_of.size(), 24u);
    EXPECT_EQ(key_to_shard.size(), 24u);
    for (const auto& [key, shard] : shard_of) EXPECT_EQ(key_to_shard.at(key), shard) << key;
}

TEST(ShardDataset, CountAndByteLimitsHold) {
    const std::string dataset = test::single_dataset();
    const std::string by_count = test::make_temp_dir("shards");
    ShardSettings s = settings_for(dataset, by_count);
    s.max_count = 7;
    EXPECT_EQ(shard_dataset(s).shards, 4);  // 7 + 7 + 7 + 3
    std::map<int, std::set<std::string>> keys;
    for (const auto& r : all_shard_members(by_count))
        keys[r.shard].insert(r.member.name.substr(0, r.member.name.find('.')));
    EXPECT_EQ(keys[0].size(), 7u);
    EXPECT_EQ(keys[3].size(), 3u);

    // A byte limit of a few samples: every shard fits it, and each (but the last) is full in
    // that the next shard's first sample would not have fitted.
    const std::string by_bytes = test::make_temp_dir("shards");
    s = settings_for(dataset, by_bytes);
    s.max_bytes = 100000;
    const ShardReport report = shard_dataset(s);
    ASSERT_GT(report.shards, 4);
    std::map<int, std::uint64_t> first_sample_bytes;
    std::string last;
    for (const auto& r : all_shard_members(by_bytes)) {
        const std::string key = r.member.name.substr(0, r.member.name.find('.'));
        if (!first_sample_bytes.count(r.shard) || key == last) {
            if (!first_sample_bytes.count(r.shard)) last = key;
            first_sample_bytes[r.shard] += 512 + (r.member.size + 511) / 512 * 512;
        }
    }
    const std::vector<std::string> files = shard_files(by_bytes);
    for (size_t i = 0; i < files.size(); ++i) {
        const std::uint64_t size = fs::file_size(by_bytes + "/" + files[i]);
        EXPECT_LE(size, s.max_bytes) << files[i];
        if (i + 1 < files.size()) {
            EXPECT_GT(size + first_sample_bytes[int(i + 1)], s.max_bytes) << files[i];
        }
    }

    // A sample larger than the limit is an error naming it, and leaves no shard.
    const std::string tiny = test::make_temp_dir("shards");
    s = settings_for(dataset, tiny);
    s.max_bytes = 20000;
    const std::string message = test::error_of([&] { shard_dataset(s); });
    EXPECT_NE(message.find("bytes in a shard, more than --max-bytes 20000"), std::string::npos)
        << message;
    EXPECT_TRUE(shard_files(tiny).empty());
}

TEST(ShardDataset, SameInputSameBytesWhateverTheThreadsAndTheSeedReorders) {
    const std::string dataset = test::multi_dataset();
    std::map<std::string, test::Tree> trees;
    for (const auto& [name, jobs, seed] :
         {std::tuple{"one", 1, 5}, std::tuple{"two", 2, 5}, std::tuple{"other", 2, 6}}) {
        const std::string out = test::make_temp_dir("shards");
        ShardSettings s = settings_for(dataset, out);
        s.jobs = jobs;
        s.order.seed = seed;
        s.order.window_images = 2;  // several windows even in a small dataset
        s.max_count = 2;
        shard_dataset(s);
        trees[name] = test::read_tree(out);
    }
    EXPECT_EQ(trees["one"], trees["two"]);
    EXPECT_NE(trees["one"].at("key_to_shard.json"), trees["other"].at("key_to_shard.json"));
    // The same samples, in another order.
    const Json a = parse_json(trees["one"].at("key_to_shard.json"), "a");
    const Json b = parse_json(trees["other"].at("key_to_shard.json"), "b");
    std::set<std::string> keys_a, keys_b;
    for (const auto& [k, v] : a.items()) keys_a.insert(k);
    for (const auto& [k, v] : b.items()) keys_b.insert(k);
    EXPECT_EQ(keys_a, keys_b);
    EXPECT_EQ(keys_a.size(), 6u);
}

TEST(ShardDataset, RerunKeepsFinishedShardsAndRefusesOtherSettings) {
    const std::string out = test::make_temp_dir("shards");
    ShardSettings s = settings_for(test::single_dataset(), out);
    s.max_count = 10;
    shard_dataset(s);
    const auto first_write = fs::last_write_time(out + "/shard-000000.tar");
    const test::Tree before = test::read_tree(out);
    const ShardReport again = shard_dataset(s);
    EXPECT_EQ(again.shards_kept, 3);
    EXPECT_EQ(again.written, 0);
    EXPECT_EQ(test::read_tree(out), before);
    EXPECT_EQ(fs::last_write_time(out + "/shard-000000.tar"), first_write);

    s.max_count = 11;
    EXPECT_EQ(test::error_of([&] { shard_dataset(s); }),
              out +
                  "/shards.json: the shards here were made with max_count = 10, this run asks "
                  "for 11; use another --out or remove the folder");
}

TEST(ShardDataset, AShardMissingItsSuccessorsIsCompletedAndAStrangeOneRefused) {
    const std::string out = test::make_temp_dir("shards");
    ShardSettings s = settings_for(test::single_dataset(), out);
    s.max_count = 10;
    shard_dataset(s);
    const test::Tree whole = test::read_tree(out);
    // As a kill after the first shard leaves it: the others and key_to_shard.json not yet there.
    fs::remove(out + "/shard-000001.tar");
    fs::remove(out + "/shard-000002.tar");
    fs::remove(key_to_shard_path(out));
    const ShardReport resumed = shard_dataset(s);
    EXPECT_EQ(resumed.shards_kept, 1);
    EXPECT_EQ(resumed.written, 14);
    test::Tree now = test::read_tree(out);
    EXPECT_EQ(now, whole);

    // A finished shard whose keys are not this run's order: refused, not mixed.
    fs::remove(out + "/shard-000001.tar");
    fs::remove(out + "/shard-000002.tar");
    fs::copy_file(out + "/shard-000000.tar", out + "/shard-000001.tar");
    const std::string message = test::error_of([&] { shard_dataset(s); });
    EXPECT_NE(message.find("shard-000001.tar: holds sample bottle_001_000_000000 where this "
                           "run's order has"),
              std::string::npos)
        << message;
}

TEST(ShardDataset, InstanceSamplesAreCropsWithTheirIntrinsics) {
    const std::string dataset = test::multi_dataset();
    const std::string out = test::make_temp_dir("shards");
    ShardSettings s = settings_for(dataset, out);
    s.samples = SampleKind::Instance;
    const ShardReport report = shard_dataset(s);
    ASSERT_GT(report.samples, 3);
    long long skipped = 0;
    for (const auto& [reason, n] : report.skipped) skipped += n;
    EXPECT_GT(skipped, 0);  // piles occlude: some instances are barely visible

    DatasetLayout layout;
    layout.root = dataset;
    int checked = 0;
    std::map<std::string, std::string> sample;
    auto check_sample = [&] {
        const Json camera = parse_json(sample.at("camera.json"), "camera.json");
        EXPECT_EQ(camera["width"], 480);
        EXPECT_EQ(camera["height"], 480);
        const Json gt9d = parse_json(sample.at("gt9d.json"), "gt9d.json");
        ASSERT_EQ(gt9d.size(), 1u);
        const Json info = parse_json(sample.at("gt_info.json"), "gt_info.json")[0];
        EXPECT_GT(info["visib_fract"].get<double>(), 0.2);
        const Json box = camera["crop_box"];
        const Json bbox = info["bbox_visib"];
        const double side = 1.5 * std::max(bbox[2].get<int>(), bbox[3].get<int>());
        EXPECT_NEAR(box[2].get<double>(), std::min(side, 480.0), 1e-9);
        // fx scales by 480 / side.
        const Json mask = parse_json(sample.at("mask_visib.json"), "mask_visib.json");
        EXPECT_EQ(mask["0"]["size"], Json::array({480, 480}));
        ++checked;
    };
    std::string key;
    for (const auto& r : all_shard_members(out)) {
        const std::string k = r.member.name.substr(0, r.member.name.find('.'));
        if (k != key && !sample.empty()) {
            check_sample();
            sample.clear();
        }
        key = k;
        sample[r.member.name.substr(k.size() + 1)] = r.member.bytes;
    }
    check_sample();
    EXPECT_EQ(checked, report.samples);
}

TEST(ShardDataset, SplitsSelectExactlyTheirImages) {
    const std::string dataset = test::single_dataset();
    const std::string dir = test::make_temp_dir("shards");
    SplitSettings split_settings;
    split_settings.test_categories = {"duck"};
    split_settings.views_per_instance = 2;
    const Splits splits = make_splits(dataset, split_settings);
    write_splits_json(dir + "/splits.json", splits);
    std::set<std::string> all;
    for (const char* name : {"train", "test_unseen_category", "test_unseen_view"}) {
        ShardSettings s = settings_for(dataset, dir + "/" + name);
        s.splits = dir + "/splits.json";
        s.split = name;
        shard_dataset(s);
        std::set<std::string> keys;
        const Json key_to_shard = read_json(key_to_shard_path(s.out));
        for (const auto& [key, shard] : key_to_shard.items()) {
            keys.insert(key);
            EXPECT_TRUE(all.insert(key).second) << key << " is in two splits";
        }
        EXPECT_EQ(int(keys.size()), splits.counts[size_t(split_from_name(name))].images) << name;
        if (std::string(name) == "test_unseen_category") {
            for (const std::string& key : keys) EXPECT_EQ(key.rfind("duck_001_000_", 0), 0u) << key;
        }
        if (std::string(name) == "test_unseen_view") {
            std::set<std::string> expected;
            for (const auto& [scene, im_ids] : splits.unseen_views)
                for (int im_id : im_ids) expected.insert(scene + "_" + bop_image_stem(im_id));
            EXPECT_EQ(keys, expected);
            EXPECT_EQ(keys.size(), 6u);  // 2 views of each of the 3 known objects
        }
    }
    EXPECT_EQ(all.size(), 24u);
}

TEST(ShardDataset, ClearErrorsForBadInput) {
    const std::string out = test::make_temp_dir("shards");
    EXPECT_EQ(test::error_of([&] { shard_dataset(settings_for(out + "/nowhere", out + "/s")); }),
              out + "/nowhere: does not exist");
    ShardSettings s = settings_for(test::single_dataset(), out + "/s");
    s.split = "test";
    EXPECT_EQ(test::error_of([&] { shard_dataset(s); }),
              test::single_dataset() + ": no split folder \"test\"; it has: train");
    s.split = "";
    s.splits = out + "/splits.json";
    EXPECT_EQ(test::error_of([&] { shard_dataset(s); }),
              out + "/splits.json: --splits needs --split NAME: which of its splits to shard");
}

}  // namespace
}  // namespace ov9d
