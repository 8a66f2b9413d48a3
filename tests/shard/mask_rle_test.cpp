// COCO RLE as bop_toolkit's binary_mask_to_rle writes it: column-major runs, unset first.
#include <gtest/gtest.h>

#include "../common/error_text.h"
#include "ov9d/core/rng.h"
#include "ov9d/shard/mask_rle.h"

namespace ov9d {
namespace {

MaskImage mask_of(int w, int h, const std::vector<int>& set_row_major) {
    MaskImage m;
    m.width = w;
    m.height = h;
    m.pixels.assign(size_t(w) * h, 0);
    for (int i : set_row_major) m.pixels[size_t(i)] = 255;
    return m;
}

TEST(MaskRle, RunsGoDownTheColumnsFirst) {
    // 3 wide, 2 high:   . X .      column-major: (0,0) (0,1) (1,0) (1,1) (2,0) (2,1)
    //                   . X X                      .     .     X     X     .     X
    const MaskRle rle = encode_mask_rle(mask_of(3, 2, {1, 4, 5}));
    EXPECT_EQ(rle.height, 2);
    EXPECT_EQ(rle.width, 3);
    EXPECT_EQ(rle.counts, (std::vector<std::uint32_t>{2, 2, 1, 1}));
    EXPECT_EQ(to_json(rle).dump(), R"({"counts":[2,2,1,1],"size":[2,3]})");
}

TEST(MaskRle, ASetFirstPixelStartsWithAZeroRunAndEmptyAndFullMasksAreOneRun) {
    EXPECT_EQ(encode_mask_rle(mask_of(2, 2, {0})).counts, (std::vector<std::uint32_t>{0, 1, 3}));
    EXPECT_EQ(encode_mask_rle(mask_of(4, 3, {})).counts, (std::vector<std::uint32_t>{12}));
    EXPECT_EQ(encode_mask_rle(mask_of(2, 1, {0, 1})).counts, (std::vector<std::uint32_t>{0, 2}));
}

TEST(MaskRle, RandomMasksRoundTripAndCountsAddUp) {
    Rng rng(42);
    for (int trial = 0; trial < 50; ++trial) {
        const int w = 1 + int(rng.below(40)), h = 1 + int(rng.below(30));
        MaskImage m = mask_of(w, h, {});
        for (auto& p : m.pixels) p = rng.uniform() < 0.3 ? 255 : 0;
        const MaskRle rle = encode_mask_rle(m);
        std::uint64_t sum = 0;
        for (auto c : rle.counts) sum += c;
        EXPECT_EQ(sum, std::uint64_t(w) * h);
        EXPECT_EQ(decode_mask_rle(rle, "t").pixels, m.pixels);
        EXPECT_EQ(decode_mask_rle(mask_rle_from_json(to_json(rle), "t"), "t").pixels, m.pixels);
    }
}

TEST(MaskRle, BadRlesAreErrorsNamingTheSource) {
    EXPECT_EQ(test::error_of([] {
                  decode_mask_rle({2, 2, {1, 2}}, "m.json");
              }),
              "m.json: RLE counts add up to 3 pixels, its size 2 x 2 has 4");
    EXPECT_NE(test::error_of([] {
                  mask_rle_from_json(Json::parse(R"({"counts": "abc", "size": [2, 2]})"), "m.json");
              }).find("compressed RLE"),
              std::string::npos);
    EXPECT_NE(test::error_of([] {
                  mask_rle_from_json(Json::parse(R"({"counts": [1, -1], "size": [2, 2]})"),
                                     "m.json");
              }).find("non-negative"),
              std::string::npos);
    EXPECT_NE(test::error_of([] {
                  mask_rle_from_json(Json::parse(R"({"counts": [4], "size": [2, 2], "extra": 1})"),
                                     "m.json");
              }).find("extra"),
              std::string::npos);
    EXPECT_NE(test::error_of([] {
                  mask_rle_from_json(Json::parse(R"({"counts": [4], "size": [2]})"), "m.json");
              }).find("size"),
              std::string::npos);
}

}  // namespace
}  // namespace ov9d
