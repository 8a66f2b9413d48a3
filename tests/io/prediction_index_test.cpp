// PredictionIndex: a prediction is found by (split, scene, im_id, gt_index); one that names no
// split by its scene name, when that name stands in one split only. An ambiguous name and two
// predictions for one instance are errors naming the file and the instance.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/io/predictions.h"

namespace ov9d {
namespace {

using Scenes = std::vector<std::pair<std::string, std::string>>;  // (split, scene)

Prediction prediction(const std::string& split, const std::string& scene, int im_id, int gt_index,
                      int obj_id = 1) {
    Prediction p;
    p.split = split;
    p.scene = scene;
    p.im_id = im_id;
    p.gt_index = gt_index;
    p.obj_id = obj_id;
    p.fit = InstanceFit::success();
    return p;
}

Prediction without_split(const std::string& scene, int im_id, int gt_index, int obj_id = 1) {
    Prediction p = prediction("", scene, im_id, gt_index, obj_id);
    p.has_split = false;
    return p;
}

// The message of the ov9d::Error that building the index throws, "" when it throws none.
std::string index_error(const std::vector<Prediction>& predictions, const Scenes& scenes) {
    try {
        PredictionIndex index(predictions, scenes, "p.json");
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "p.json");
        return e.reason();
    }
    return "";
}

TEST(PredictionIndex, AGivenSplitIsMatchedExactly) {
    // The same scene name in two splits: each prediction is its own split's.
    const std::vector<Prediction> predictions = {prediction("train", "mug_001_000", 3, 0, 11),
                                                 prediction("test", "mug_001_000", 3, 0, 12),
                                                 prediction("test", "mug_001_000", 3, 1, 13)};
    const Scenes scenes = {{"test", "mug_001_000"}, {"train", "mug_001_000"}};
    const PredictionIndex index(predictions, scenes, "p.json");
    ASSERT_NE(index.find("train", "mug_001_000", 3, 0), nullptr);
    EXPECT_EQ(index.find("train", "mug_001_000", 3, 0)->obj_id, 11);
    ASSERT_NE(index.find("test", "mug_001_000", 3, 0), nullptr);
    EXPECT_EQ(index.find("test", "mug_001_000", 3, 0)->obj_id, 12);
    EXPECT_EQ(index.find("test", "mug_001_000", 3, 1)->obj_id, 13);
    EXPECT_EQ(index.find("train", "mug_001_000", 3, 1), nullptr);  // the other split's
    EXPECT_EQ(index.find("val", "mug_001_000", 3, 0), nullptr);
    EXPECT_EQ(index.find("train", "mug_001_000", 4, 0), nullptr);
    // A split the dataset does not have is kept under its name and matches nothing there.
    const std::vector<Prediction> in_val = {prediction("val", "mug_001_000", 3, 0)};
    const PredictionIndex elsewhere(in_val, scenes, "p.json");
    EXPECT_EQ(elsewhere.find("train", "mug_001_000", 3, 0), nullptr);
    EXPECT_EQ(elsewhere.find("test", "mug_001_000", 3, 0), nullptr);
}

TEST(PredictionIndex, NoSplitAndAUniqueSceneNameMatchesThatScenesSplit) {
    const Scenes scenes = {{"test", "bowl_002_000"}, {"train", "mug_001_000"}};
    const std::vector<Prediction> predictions = {without_split("mug_001_000", 0, 0, 21),
                                                 without_split("bowl_002_000", 5, 2, 22)};
    const PredictionIndex index(predictions, scenes, "p.json");
    ASSERT_NE(index.find("train", "mug_001_000", 0, 0), nullptr);
    EXPECT_EQ(index.find("train", "mug_001_000", 0, 0)->obj_id, 21);
    ASSERT_NE(index.find("test", "bowl_002_000", 5, 2), nullptr);
    EXPECT_EQ(index.find("test", "bowl_002_000", 5, 2)->obj_id, 22);
    // Not under the empty split it was read with, nor under another.
    EXPECT_EQ(index.find("", "mug_001_000", 0, 0), nullptr);
    EXPECT_EQ(index.find("test", "mug_001_000", 0, 0), nullptr);
    // Scenes at the dataset root have the split "": found there.
    const std::vector<Prediction> at_root = {without_split("000007", 1, 0, 23)};
    const PredictionIndex root(at_root, {{"", "000007"}}, "p.json");
    ASSERT_NE(root.find("", "000007", 1, 0), nullptr);
    EXPECT_EQ(root.find("", "000007", 1, 0)->obj_id, 23);
}

TEST(PredictionIndex, NoSplitAndASceneNameInSeveralSplitsIsAnErrorNamingThem) {
    const Scenes scenes = {
        {"test", "mug_001_000"}, {"train", "bowl_002_000"}, {"train", "mug_001_000"}};
    const std::string error = index_error({without_split("mug_001_000", 0, 0)}, scenes);
    EXPECT_EQ(error,
              "a prediction names scene 'mug_001_000' without a split, and the dataset has that "
              "scene in splits 'test', 'train'; give each prediction its \"split\"");
    // The unique one alone is fine; with a split the ambiguous one is too.
    EXPECT_EQ(index_error({without_split("bowl_002_000", 0, 0)}, scenes), "");
    EXPECT_EQ(index_error({prediction("test", "mug_001_000", 0, 0)}, scenes), "");
}

TEST(PredictionIndex, NoSplitAndAnUnknownSceneMatchesNothing) {
    const Scenes scenes = {{"train", "mug_001_000"}};
    const std::vector<Prediction> predictions = {without_split("cup_003_000", 0, 0),
                                                 without_split("mug_001_000", 0, 0)};
    const PredictionIndex index(predictions, scenes, "p.json");
    EXPECT_EQ(index.find("train", "cup_003_000", 0, 0), nullptr);
    EXPECT_EQ(index.find("", "cup_003_000", 0, 0), nullptr);
    EXPECT_NE(index.find("train", "mug_001_000", 0, 0), nullptr);
}

TEST(PredictionIndex, TwoPredictionsForOneInstanceAreAnError) {
    const Scenes scenes = {{"train", "mug_001_000"}, {"", "000007"}};
    EXPECT_EQ(index_error({prediction("train", "mug_001_000", 3, 1),
                           prediction("train", "mug_001_000", 3, 1)},
                          scenes),
              "two predictions for train/mug_001_000 im 3 gt 1");
    // One with the split and one without that resolves to it: the same instance.
    EXPECT_EQ(
        index_error({prediction("train", "mug_001_000", 3, 1), without_split("mug_001_000", 3, 1)},
                    scenes),
        "two predictions for train/mug_001_000 im 3 gt 1");
    EXPECT_EQ(index_error({without_split("000007", 0, 2), without_split("000007", 0, 2)}, scenes),
              "two predictions for 000007 im 0 gt 2");
    // Another gt_index, im_id or split is another instance.
    EXPECT_EQ(
        index_error(
            {prediction("train", "mug_001_000", 3, 1), prediction("train", "mug_001_000", 3, 2),
             prediction("train", "mug_001_000", 4, 1), prediction("test", "mug_001_000", 3, 1)},
            scenes),
        "");
}

}  // namespace
}  // namespace ov9d
