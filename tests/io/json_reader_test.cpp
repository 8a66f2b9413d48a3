// The one typed JSON reader: values by type with the key path in every error, and unknown keys
// reported after reading (an error naming the path and the key it was probably meant to be, a
// warning counted per key path, or kept for writing back).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "common/error_text.h"
#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {
namespace {

using test::error_of;

TEST(JsonReader, ReadsTypedValuesAndDefaults) {
    const Json json = parse_json(
        R"({"n": 2.5, "i": 7, "s": "x", "b": true, "v": [1, 2, 3], "u": 18446744073709551615,
            "R": [0, -1, 0, 1, 0, 0, 0, 0, 1], "nothing": null})",
        "t.json");
    JsonReader r(json, "t.json");
    EXPECT_EQ(r.number("n"), 2.5);
    EXPECT_EQ(r.integer("i"), 7);
    EXPECT_EQ(r.number("i"), 7.0);  // integers are numbers
    EXPECT_EQ(r.string("s"), "x");
    EXPECT_TRUE(r.boolean("b", false));
    EXPECT_EQ(r.vec3("v"), Vec3(1, 2, 3));
    EXPECT_EQ(r.unsigned_integer("u", 0), 18446744073709551615ull);
    EXPECT_EQ(r.rotation("R")(0, 1), -1.0);
    // Absent and null take the fallback.
    EXPECT_EQ(r.number("missing", 4.0), 4.0);
    EXPECT_EQ(r.string("nothing", "d"), "d");
    EXPECT_FALSE(r.has("nothing"));
    r.finish();
}

TEST(JsonReader, ErrorsNameTheFileAndTheKeyPath) {
    const Json json = parse_json(
        R"({"lights": {"count": "3", "v": [1, 2]}, "objects": [{"name": 5}], "R": [1,0,0,0,1,0,0,0,2]})",
        "recipe.json");
    JsonReader r(json, "recipe.json");
    EXPECT_EQ(error_of([&] { r.child("lights").integer("count", 1); }),
              "recipe.json: lights.count is a string, expected an integer");
    EXPECT_EQ(error_of([&] { r.child("lights").vec3("v"); }),
              "recipe.json: lights.v has 2 numbers, expected 3");
    EXPECT_EQ(error_of([&] { r.elements("objects")[0].string("name"); }),
              "recipe.json: objects[0].name is a number, expected a string");
    EXPECT_EQ(error_of([&] { r.string("title"); }), "recipe.json: missing title");
    EXPECT_EQ(error_of([&] { r.rotation("R"); }), "recipe.json: R is not a rotation matrix");
    EXPECT_EQ(error_of([&] { r.child("objects"); }),
              "recipe.json: objects is an array, expected an object");
    // A context names the entry, as BOP's files are keyed by ids.
    const Json gt = parse_json(R"({"cam_t_m2c": [1, 2]})", "scene_gt.json");
    JsonReader entry(gt, "scene_gt.json", UnknownKeys::Keep, "im 12, gt 3");
    EXPECT_EQ(error_of([&] { entry.vec3("cam_t_m2c"); }),
              "scene_gt.json: im 12, gt 3: cam_t_m2c has 2 numbers, expected 3");
}

TEST(JsonReader, UnknownKeyIsAnErrorWithItsPathAndTheLikelyKey) {
    const Json json =
        parse_json(R"({"views": 3, "lights": {"cont": [1, 2], "type": "rect"}})", "recipe.json");
    JsonReader r(json, "recipe.json", UnknownKeys::Error, "", "see scenes/README.md");
    r.integer("views", 1);
    JsonReader lights = r.child("lights");
    lights.integer("count", 1);
    lights.string("type", "rect");
    EXPECT_EQ(error_of([&] { r.finish(); }),
              "recipe.json: unknown key 'lights.cont' (did you mean 'lights.count'?); see "
              "scenes/README.md");
    // Far from every known key: no suggestion.
    const Json other = parse_json(R"({"views": 3, "zzzzzzzz": 1})", "r.json");
    JsonReader o(other, "r.json");
    o.integer("views", 1);
    EXPECT_EQ(error_of([&] { o.finish(); }), "r.json: unknown key 'zzzzzzzz'");
    // Keys of array elements carry their index.
    const Json set =
        parse_json(R"({"objects": [{"name": "a"}, {"name": "b", "colour": 1}]})", "objectset.json");
    JsonReader s(set, "objectset.json");
    for (JsonReader& e : s.elements("objects")) e.string("name");
    EXPECT_EQ(error_of([&] { s.finish(); }), "objectset.json: unknown key 'objects[1].colour'");
}

TEST(JsonReader, AMissingKeyNamesTheUnreadKeyThatIsLikelyItsTypo) {
    const Json json = parse_json(R"({"scen": "a", "im_id": 3})", "p.json");
    JsonReader r(json, "p.json");
    r.integer("im_id");
    EXPECT_EQ(error_of([&] { r.string("scene"); }),
              "p.json: missing scene (is 'scen' meant to be it?)");
    EXPECT_EQ(error_of([&] { r.string("category"); }), "p.json: missing category");
}

TEST(JsonReader, UnknownKeysOfInterchangeFilesAreWarnedOncePerPath) {
    std::vector<std::string> lines;
    auto previous = set_log_sink([&](const std::string& line) { lines.push_back(line); });
    const Json json =
        parse_json(R"({"predictions": [{"scene": "a", "mask": 1}, {"scene": "b", "mask": 2},
                                       {"scene": "c", "extra": 3}], "tool": "x"})",
                   "pred.json");
    JsonReader r(json, "pred.json", UnknownKeys::Warn);
    for (JsonReader& p : r.elements("predictions")) p.string("scene");
    r.finish();
    set_log_sink(previous);
    // In reading order: the top object first, then each prediction.
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "warning: pred.json: unknown key 'tool' ignored");
    EXPECT_EQ(lines[1], "warning: pred.json: unknown key 'predictions[0].mask' ignored (2 times)");
    EXPECT_EQ(lines[2], "warning: pred.json: unknown key 'predictions[2].extra' ignored");
}

TEST(JsonReader, KeptKeysAreWhatNoGetterRead) {
    const Json json = parse_json(R"({"obj_id": 1, "elev": 30, "mode": "x"})", "gt.json");
    JsonReader r(json, "gt.json", UnknownKeys::Keep);
    r.integer("obj_id");
    EXPECT_EQ(r.unread(), parse_json(R"({"elev": 30, "mode": "x"})", "want"));
    r.finish();  // keeps: never throws
}

}  // namespace
}  // namespace ov9d
