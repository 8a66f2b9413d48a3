// check_shards on the shards of a hand-built dataset (check/tiny_dataset.h, five one-image
// scenes, two samples per shard): clean they have no finding; each copy corrupted one way gives
// the finding that names the check, the shard and the sample, and nothing throws.
#include "ov9d/shard/shard_check.h"
#include "../check/findings_of.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include <tbb/global_control.h>

#include "check/tiny_dataset.h"
#include "cli/run_cli.h"
#include "common/error_text.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/shard/mask_rle.h"
#include "ov9d/shard/shard_dataset.h"
#include "ov9d/shard/shard_folder.h"
#include "ov9d/shard/shard_sample.h"
#include "ov9d/shard/tar_shard_reader.h"
#include "ov9d/shard/tar_shard_writer.h"

namespace ov9d {
namespace {

namespace fs = std::filesystem;
using check_test::kH;
using check_test::kW;

constexpr int kScenes = 5, kPerShard = 2;  // shards of 2, 2 and 1 samples
constexpr int kMembers = 9;                // every suffix, NOCS included

std::vector<TarMember> members_of(const std::string& shard) {
    std::vector<TarMember> members;
    read_tar_members(shard, true, [&](const TarMember& m) { members.push_back(m); });
    return members;
}

// Rewrites `shard` with `members`, as ov9d shard writes a tar.
void write_members(const std::string& shard, const std::vector<TarMember>& members) {
    TarShardWriter writer(shard);
    for (const TarMember& m : members) writer.add(m.name, m.bytes);
    writer.finish();
}

std::string key_of(const TarMember& m) {
    return m.name.substr(0, m.name.find('.'));
}

// Changes the bytes of the member `<key of the shard's first sample>.<suffix>`; returns the key.
std::string edit_first_sample(const std::string& shard, const std::string& suffix,
                              const std::function<void(std::string*)>& edit) {
    std::vector<TarMember> members = members_of(shard);
    const std::string key = key_of(members.front());
    for (TarMember& m : members)
        if (m.name == key + "." + suffix) edit(&m.bytes);
    write_members(shard, members);
    return key;
}

using test::all_lines;
using test::of_check;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

class ShardCheck : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dataset_ = new std::string(test::make_temp_dir("shard_check_dataset"));
        for (int s = 0; s < kScenes; ++s) check_test::write_tiny_scene(*dataset_, scene_name(s));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dataset_);
        delete dataset_;
    }
    void SetUp() override {
        out_ = test::make_temp_dir("shard_check_out");
        shard(*dataset_);
    }
    void TearDown() override { fs::remove_all(out_); }

    static std::string scene_name(int s) {
        char name[16];
        std::snprintf(name, sizeof name, "%06d", s);
        return name;
    }
    void shard(const std::string& dataset) {
        fs::remove_all(out_);
        ShardSettings settings;
        settings.dataset = dataset;
        settings.out = out_;
        settings.max_count = kPerShard;
        shard_dataset(settings);
    }
    std::string shard_path(int index) const { return out_ + "/" + shard_file_name(index); }
    ShardCheckReport check() const { return check_shards(out_); }

    // The one error of `report`, which must be of `check`, in file `file`.
    static Finding only_error(const ShardCheckReport& report, const std::string& check,
                              const std::string& file) {
        EXPECT_EQ(report.errors, 1) << all_lines(report);
        const std::vector<Finding> found = of_check(report, check);
        EXPECT_EQ(found.size(), 1u) << all_lines(report);
        if (found.empty()) return {};
        EXPECT_EQ(found[0].severity, Severity::Error);
        EXPECT_EQ(found[0].file, file);
        return found[0];
    }

    static std::string* dataset_;
    std::string out_;
};

std::string* ShardCheck::dataset_ = nullptr;

TEST_F(ShardCheck, CleanShardsHaveNoFinding) {
    const ShardCheckReport r = check();
    EXPECT_TRUE(r.findings.empty()) << all_lines(r);
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.shards, 3);
    EXPECT_EQ(r.samples, kScenes);
    EXPECT_EQ(r.members, kScenes * kMembers);
    EXPECT_EQ(shard_summary_line(r),
              "checked 3 shards, 5 samples, 45 members: 0 errors, 0 warnings");
    const Json json = to_json(r);
    EXPECT_EQ(json["shards"], 3);
    EXPECT_EQ(json["samples"], kScenes);
    EXPECT_FALSE(json.contains("scenes"));
    EXPECT_TRUE(json["ok"].get<bool>());
}

TEST_F(ShardCheck, SummaryLineSeparatesThousands) {
    ShardCheckReport r;
    r.shards = 3;
    r.samples = 2500;
    r.members = 22500;
    r.errors = 1;
    EXPECT_EQ(shard_summary_line(r),
              "checked 3 shards, 2,500 samples, 22,500 members: 1 error, 0 warnings");
}

TEST_F(ShardCheck, IsShardFolderTellsShardsFromDatasets) {
    EXPECT_TRUE(is_shard_folder(out_));
    EXPECT_FALSE(is_shard_folder(*dataset_));
    EXPECT_FALSE(is_shard_folder(out_ + "/missing"));
}

TEST_F(ShardCheck, MissingOrEmptyFolderThrows) {
    EXPECT_TRUE(
        contains(test::error_of([&] { check_shards(out_ + "/missing"); }), "does not exist"));
    const std::string empty = out_ + "/empty";
    fs::create_directories(empty);
    EXPECT_TRUE(contains(test::error_of([&] { check_shards(empty); }), "holds no shard"));
}

TEST_F(ShardCheck, TruncatedShardNamesTheShard) {
    // Cut inside the first member's data: its 512 header bytes and 8 of its data.
    fs::resize_file(shard_path(1), 520);
    const Finding f = only_error(check(), "tar", shard_path(1));
    EXPECT_TRUE(contains(f.message, "truncated")) << f.message;
    EXPECT_TRUE(contains(format_finding(f), "shard-000001.tar")) << format_finding(f);
}

TEST_F(ShardCheck, TruncationMidShardKeepsTheSamplesBeforeIt) {
    // Shard 0 cut inside its second sample: the first sample is still read and checked.
    const std::vector<TarMember> members = members_of(shard_path(0));
    std::uint64_t first_sample = 0;
    for (int i = 0; i < kMembers; ++i) first_sample += tar_member_bytes(members[size_t(i)].size);
    fs::resize_file(shard_path(0), first_sample + 520);
    const ShardCheckReport r = check();
    const Finding f = only_error(r, "tar", shard_path(0));
    EXPECT_TRUE(contains(f.message, key_of(members[kMembers]))) << f.message;
    EXPECT_EQ(r.samples, kScenes - 1);
}

TEST_F(ShardCheck, TarCutBetweenMembersNamesTheShard) {
    // libarchive reads a tar cut exactly between two members as whole; the end blocks are gone.
    const std::vector<TarMember> members = members_of(shard_path(0));
    std::uint64_t bytes = 0;
    for (int i = 0; i < kMembers + 3; ++i) bytes += tar_member_bytes(members[size_t(i)].size);
    fs::resize_file(shard_path(0), bytes);
    const ShardCheckReport r = check();
    const Finding f = only_error(r, "tar", shard_path(0));
    EXPECT_TRUE(contains(f.message, "no end-of-archive blocks: cut short after member " +
                                        members[kMembers + 2].name))
        << f.message;
    EXPECT_EQ(r.samples, kScenes);  // the cut sample's members so far are checked
}

TEST_F(ShardCheck, NotATarNamesTheShard) {
    test::write_text(shard_path(1), "these are not the bytes of a tar archive\n");
    const Finding f = only_error(check(), "tar", shard_path(1));
    EXPECT_TRUE(contains(format_finding(f), "shard-000001.tar"));
}

TEST_F(ShardCheck, MissingMemberNamesTheSample) {
    std::vector<TarMember> members = members_of(shard_path(0));
    const std::string key = key_of(members.front());
    members.erase(std::find_if(members.begin(), members.end(),
                               [&](const TarMember& m) { return m.name == key + ".gt9d.json"; }));
    write_members(shard_path(0), members);
    const Finding f = only_error(check(), "members", shard_path(0));
    EXPECT_EQ(f.message, "sample " + key + " has no gt9d.json");
}

TEST_F(ShardCheck, MissingRgbNamesTheSample) {
    std::vector<TarMember> members = members_of(shard_path(2));
    const std::string key = key_of(members.front());
    members.erase(members.begin());  // rgb.png
    write_members(shard_path(2), members);
    const Finding f = only_error(check(), "members", shard_path(2));
    EXPECT_TRUE(contains(f.message, key) && contains(f.message, "rgb")) << f.message;
}

TEST_F(ShardCheck, UnknownSuffixIsAnError) {
    std::vector<TarMember> members = members_of(shard_path(0));
    TarMember extra = members[1];
    extra.name = key_of(extra) + ".depth.exr";
    members.insert(members.begin() + 2, extra);
    write_members(shard_path(0), members);
    const Finding f = only_error(check(), "members", shard_path(0));
    EXPECT_TRUE(contains(f.message, extra.name)) << f.message;
}

TEST_F(ShardCheck, RleCountsThatDoNotAddUpNameTheSample) {
    const std::string key = edit_first_sample(shard_path(0), "mask.json", [](std::string* b) {
        Json masks = parse_json(*b, "mask.json");
        masks["0"]["counts"].back() = masks["0"]["counts"].back().get<int>() + 1;
        *b = dump_bop_json(masks);
    });
    const Finding f = only_error(check(), "rle", shard_path(0));
    EXPECT_TRUE(contains(f.message, "sample " + key + ": mask.json \"0\"")) << f.message;
    EXPECT_TRUE(contains(f.message, "add up to 49")) << f.message;
}

TEST_F(ShardCheck, MaskSizeOtherThanCameraNamesTheSample) {
    const std::string key = edit_first_sample(shard_path(1), "mask_visib.json", [](std::string* b) {
        const MaskImage wide{kW + 2, kH, 1, std::vector<std::uint8_t>((kW + 2) * kH, 0)};
        *b = dump_bop_json(Json{{"0", to_json(encode_mask_rle(wide))}});
    });
    const Finding f = only_error(check(), "rle", shard_path(1));
    EXPECT_EQ(f.message, "sample " + key +
                             ": mask_visib.json \"0\": size [6, 10] is not camera.json's [6, 8] "
                             "(height, width)");
}

TEST_F(ShardCheck, MaskCountOtherThanGtNamesTheSample) {
    const std::string key = edit_first_sample(shard_path(0), "mask.json", [](std::string* b) {
        Json masks = parse_json(*b, "mask.json");
        masks["1"] = masks["0"];
        *b = dump_bop_json(masks);
    });
    const Finding f = only_error(check(), "instances", shard_path(0));
    EXPECT_EQ(f.message, "sample " + key + ": mask.json has 2 masks, gt.json 1 instance");
}

TEST_F(ShardCheck, Gt9dLengthOtherThanGtNamesTheSample) {
    const std::string key = edit_first_sample(shard_path(0), "gt9d.json", [](std::string* b) {
        Json gt9d = parse_json(*b, "gt9d.json");
        gt9d.push_back(gt9d[0]);
        *b = dump_bop_json(gt9d);
    });
    const Finding f = only_error(check(), "instances", shard_path(0));
    EXPECT_EQ(f.message, "sample " + key + ": gt9d.json has 2 entries, gt.json 1");
}

TEST_F(ShardCheck, BrokenJsonNamesTheSample) {
    const std::string key = edit_first_sample(shard_path(0), "gt_info.json",
                                              [](std::string* b) { b->resize(b->size() / 2); });
    const Finding f = only_error(check(), "json", shard_path(0));
    EXPECT_TRUE(contains(f.message, "sample " + key + ": gt_info.json")) << f.message;
}

TEST_F(ShardCheck, PngSizeOtherThanCameraNamesTheSample) {
    const std::string key = edit_first_sample(shard_path(0), "depth.png", [](std::string* b) {
        (*b)[19] = char(kW + 1);  // IHDR width, big-endian at offset 16
    });
    const Finding f = only_error(check(), "image_size", shard_path(0));
    EXPECT_EQ(f.message, "sample " + key + ": depth.png is 9 × 6, camera.json says 8 × 6");
}

TEST_F(ShardCheck, JpegRgbIsReadForItsSize) {
    // One scene's rgb as a JPEG of the right size, another's of the wrong size.
    const std::string dataset = test::make_temp_dir("shard_check_jpeg");
    fs::copy(*dataset_, dataset, fs::copy_options::recursive);
    auto to_jpeg = [&](int scene, int width) {
        const std::string rgb = dataset + "/train/" + scene_name(scene) + "/rgb/000000";
        fs::remove(rgb + ".png");
        write_rgb_image(rgb + ".jpg",
                        Rgb8Image{width, kH, 3, std::vector<std::uint8_t>(width * kH * 3, 90)});
    };
    to_jpeg(0, kW);
    to_jpeg(3, kW + 4);
    shard(dataset);
    fs::remove_all(dataset);
    const ShardCheckReport r = check();
    ASSERT_EQ(r.errors, 1) << all_lines(r);
    const Finding f = of_check(r, "image_size").at(0);
    EXPECT_EQ(f.message, "sample 000003_000000: rgb.jpg is 12 × 6, camera.json says 8 × 6");
}

TEST_F(ShardCheck, DuplicateKeyAcrossShardsNamesBothShards) {
    // Shard 2 gets a copy of shard 0's first sample besides its own.
    const std::vector<TarMember> first = members_of(shard_path(0));
    std::vector<TarMember> last = members_of(shard_path(2));
    last.insert(last.end(), first.begin(), first.begin() + kMembers);
    write_members(shard_path(2), last);
    const ShardCheckReport r = check();
    const std::vector<Finding> found = of_check(r, "duplicate_key");
    ASSERT_EQ(found.size(), 1u) << all_lines(r);
    EXPECT_EQ(found[0].file, shard_path(2));
    EXPECT_EQ(found[0].message, "sample " + key_of(first.front()) + " is also in shard-000000.tar");
}

TEST_F(ShardCheck, DuplicateKeyWithinAShard) {
    std::vector<TarMember> members = members_of(shard_path(0));
    members.insert(members.end(), members.begin(), members.begin() + kMembers);
    write_members(shard_path(0), members);
    const ShardCheckReport r = check();
    const std::vector<Finding> found = of_check(r, "duplicate_key");
    ASSERT_EQ(found.size(), 1u) << all_lines(r);
    EXPECT_EQ(found[0].message,
              "sample " + key_of(members.front()) + " appears twice in this shard");
}

TEST_F(ShardCheck, NonAdjacentMembersNameTheSample) {
    // The first sample's gt9d.json moved after the second sample's members.
    std::vector<TarMember> members = members_of(shard_path(0));
    const TarMember moved = members[kMembers - 1];
    members.erase(members.begin() + (kMembers - 1));
    members.push_back(moved);
    write_members(shard_path(0), members);
    const Finding f = only_error(check(), "adjacent", shard_path(0));
    EXPECT_EQ(f.message, "the members of sample " + key_of(moved) + " are not adjacent: " +
                             moved.name + " comes after " + key_of(members[kMembers - 1]) + "'s");
}

TEST_F(ShardCheck, MembersOutOfOrderNameTheSample) {
    std::vector<TarMember> members = members_of(shard_path(0));
    std::swap(members[5], members[6]);  // camera.json ↔ gt.json
    write_members(shard_path(0), members);
    const Finding f = only_error(check(), "member_order", shard_path(0));
    EXPECT_TRUE(
        contains(f.message, "sample " + key_of(members[0]) + ": camera.json comes after gt.json"))
        << f.message;
}

TEST_F(ShardCheck, KeyToShardMissingAKeyNamesIt) {
    const std::string path = key_to_shard_path(out_);
    Json map = read_json(path);
    const std::string key = map.begin().key();
    const int shard = map.begin().value();
    map.erase(key);
    write_bop_json(path, map);
    const Finding f = only_error(check(), "key_to_shard", path);
    EXPECT_EQ(f.message,
              "lacks 1 key of the shards: " + key + " (in " + shard_file_name(shard) + ")");
}

TEST_F(ShardCheck, KeyToShardWithAWrongShardNamesIt) {
    const std::string path = key_to_shard_path(out_);
    Json map = read_json(path);
    std::string key;
    for (const auto& [k, v] : map.items())
        if (v == 0) key = k;
    map[key] = 2;
    write_bop_json(path, map);
    const Finding f = only_error(check(), "key_to_shard", path);
    EXPECT_EQ(f.message, "maps 1 key to the wrong shard: " + key + " → 2, is in shard-000000.tar");
}

TEST_F(ShardCheck, KeyToShardWithAnExtraKeyNamesIt) {
    const std::string path = key_to_shard_path(out_);
    Json map = read_json(path);
    map["999999_000000"] = 1;
    write_bop_json(path, map);
    const Finding f = only_error(check(), "key_to_shard", path);
    EXPECT_TRUE(contains(f.message, "999999_000000 → 1")) << f.message;
}

TEST_F(ShardCheck, MissingKeyToShardIsAnError) {
    fs::remove(key_to_shard_path(out_));
    const Finding f = only_error(check(), "key_to_shard", key_to_shard_path(out_));
    EXPECT_TRUE(contains(f.message, "missing")) << f.message;
}

TEST_F(ShardCheck, ManyMissingKeysAreCountedAndTheFirstFewNamed) {
    write_bop_json(key_to_shard_path(out_), Json::object());
    const Finding f = only_error(check(), "key_to_shard", key_to_shard_path(out_));
    EXPECT_TRUE(contains(f.message, "lacks 5 keys of the shards: ")) << f.message;
    EXPECT_FALSE(contains(f.message, "in all")) << f.message;  // 5 named: all of them
}

TEST_F(ShardCheck, ShardsJsonCountsMustMatch) {
    Json manifest = read_json(shards_json_path(out_));
    manifest["samples_total"] = 7;
    write_bop_json(shards_json_path(out_), manifest);
    const Finding f = only_error(check(), "shards_json", shards_json_path(out_));
    EXPECT_EQ(f.message, "\"samples_total\" is 7, the folder holds 5 samples");
}

TEST_F(ShardCheck, UnfinishedRunIsAWarning) {
    // What a killed run leaves: shards.json still "writing", a temporary, no key_to_shard.json
    // yet (which is an error: a loader cannot use the folder).
    Json manifest = read_json(shards_json_path(out_));
    manifest["status"] = "writing";
    write_bop_json(shards_json_path(out_), manifest);
    test::write_text(out_ + "/.shard-000003.tar.tmp.4242", "half a shard");
    const ShardCheckReport r = check();
    EXPECT_EQ(r.warnings, 2) << all_lines(r);
    ASSERT_EQ(of_check(r, "shards_json").size(), 1u);
    EXPECT_EQ(of_check(r, "shards_json")[0].severity, Severity::Warning);
    ASSERT_EQ(of_check(r, "temporary").size(), 1u);
    EXPECT_EQ(of_check(r, "temporary")[0].file, out_ + "/.shard-000003.tar.tmp.4242");
    EXPECT_TRUE(r.ok()) << all_lines(r);

    fs::remove(key_to_shard_path(out_));
    const Finding f = only_error(check(), "key_to_shard", key_to_shard_path(out_));
    EXPECT_TRUE(contains(f.message, "did not finish")) << f.message;
}

TEST_F(ShardCheck, MissingShardsJsonIsAWarning) {
    fs::remove(shards_json_path(out_));
    const ShardCheckReport r = check();
    EXPECT_TRUE(r.ok()) << all_lines(r);
    ASSERT_EQ(of_check(r, "shards_json").size(), 1u);
    EXPECT_EQ(of_check(r, "shards_json")[0].severity, Severity::Warning);
}

TEST_F(ShardCheck, GapInShardNumbersIsAnError) {
    fs::rename(shard_path(2), shard_path(3));
    const ShardCheckReport r = check();
    ASSERT_EQ(of_check(r, "shard_files").size(), 1u) << all_lines(r);
    EXPECT_EQ(of_check(r, "shard_files")[0].file, shard_path(2));
    EXPECT_TRUE(contains(of_check(r, "shard_files")[0].message, "shard-000003.tar exists"));
}

// ustar's mode field (offset 100, octal) and its header checksum, recomputed.
void set_first_member_mode(const std::string& shard, const char* mode_octal7) {
    std::fstream f(shard, std::ios::in | std::ios::out | std::ios::binary);
    char header[512];
    f.read(header, 512);
    std::snprintf(header + 100, 8, "%s", mode_octal7);
    std::memset(header + 148, ' ', 8);
    unsigned sum = 0;
    for (unsigned char c : header) sum += c;
    std::snprintf(header + 148, 8, "%06o", sum);
    header[155] = ' ';
    f.seekp(0);
    f.write(header, 512);
}

TEST_F(ShardCheck, OtherTarMetadataIsAWarning) {
    set_first_member_mode(shard_path(1), "0000644");
    const ShardCheckReport r = check();
    EXPECT_TRUE(r.ok()) << all_lines(r);
    ASSERT_EQ(of_check(r, "metadata").size(), 1u) << all_lines(r);
    const Finding f = of_check(r, "metadata")[0];
    EXPECT_EQ(f.severity, Severity::Warning);
    EXPECT_EQ(f.file, shard_path(1));
    EXPECT_TRUE(contains(f.message, "1 members differ") && contains(f.message, "mode 0644"))
        << f.message;
}

TEST_F(ShardCheck, ReportDoesNotDependOnThreadCount) {
    // Several problems in several shards.
    fs::resize_file(shard_path(2), 700);
    edit_first_sample(shard_path(0), "mask.json", [](std::string* b) { b->insert(0, "x"); });
    edit_first_sample(shard_path(1), "camera.json", [](std::string* b) { *b = "{}"; });
    const ShardCheckReport many = check();
    ShardCheckReport one;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = check();
    }
    EXPECT_GE(many.errors, 3);
    EXPECT_EQ(all_lines(one), all_lines(many));
}

}  // namespace
}  // namespace ov9d
