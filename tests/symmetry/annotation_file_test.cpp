// Symmetry annotation files: the shipped annotations read as they say, and every malformed file
// is an ov9d::Error naming it; a missing annotation is no annotation.
#include "ov9d/symmetry/annotation_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::put_file;
using io_test::TempDir;

const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";

// Reading `text` as <dir>/<stem>.json throws an ov9d::Error naming that file, whose message
// contains `expected`.
void expect_error(const std::string& stem, const std::string& text, const std::string& expected) {
    SCOPED_TRACE(text);
    TempDir dir;
    const std::string path = dir / (stem + ".json");
    put_file(path, text);
    try {
        read_symmetry_annotation(path);
        ADD_FAILURE() << "no error; expected one containing: " << expected;
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(e.reason().find(expected), std::string::npos)
            << "message: " << e.reason() << "\nexpected to contain: " << expected;
    }
}

TEST(AnnotationFile, ShippedCanIsContinuousAboutZWithAFlip) {
    const SymmetryAnnotation a = read_symmetry_annotation(kAnnotations + "/can_001.json");
    EXPECT_EQ(a.name, "can_001");
    EXPECT_FALSE(a.note.empty());
    ASSERT_EQ(a.symmetries_continuous.size(), 1u);
    EXPECT_EQ(a.symmetries_continuous[0].axis, Vec3(0, 0, 1));
    EXPECT_EQ(a.symmetries_continuous[0].offset, Vec3::Zero());
    ASSERT_EQ(a.symmetries_discrete.size(), 1u);
    const Mat3 flip = Vec3(1, -1, -1).asDiagonal();
    EXPECT_EQ(a.symmetries_discrete[0].R, flip);
    EXPECT_EQ(a.symmetries_discrete[0].t, Vec3::Zero());
}

TEST(AnnotationFile, ShippedDuckHasNone) {
    const SymmetryAnnotation a = read_symmetry_annotation(kAnnotations + "/duck_001.json");
    EXPECT_EQ(a.name, "duck_001");
    EXPECT_TRUE(a.symmetries_continuous.empty());
    EXPECT_TRUE(a.symmetries_discrete.empty());
    EXPECT_FALSE(a.note.empty());
}

TEST(AnnotationFile, EveryShippedAnnotationReads) {
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kAnnotations)) {
        const std::string stem = entry.path().stem().string();
        if (entry.path().extension() != ".json" || stem == "schema") continue;
        SCOPED_TRACE(entry.path().string());
        const SymmetryAnnotation a = read_symmetry_annotation(entry.path().string());
        EXPECT_EQ(a.name, stem);
        for (const ContinuousSymmetry& s : a.symmetries_continuous)
            EXPECT_NEAR(s.axis.norm(), 1.0, 1e-12);
        for (const RigidTransform& t : a.symmetries_discrete) EXPECT_TRUE(is_rotation(t.R, 1e-9));
        ++n;
    }
    EXPECT_GE(n, 4);
    const SymmetryAnnotation bottle = read_symmetry_annotation(kAnnotations + "/bottle_001.json");
    EXPECT_EQ(bottle.symmetries_continuous.size(), 1u);
    EXPECT_TRUE(bottle.symmetries_discrete.empty());
}

TEST(AnnotationFile, OptionalKeysAndNormalisedAxis) {
    TempDir dir;
    // No name: the file's stem. The axis is made unit length; the offset is kept.
    put_file(dir / "mug_002.json",
             R"({"symmetries_continuous": [{"axis": [0, 5, 0], "offset": [1, 2, 3]}],
                 "symmetries_discrete": []})");
    const SymmetryAnnotation a = read_symmetry_annotation(dir / "mug_002.json");
    EXPECT_EQ(a.name, "mug_002");
    EXPECT_EQ(a.note, "");
    ASSERT_EQ(a.symmetries_continuous.size(), 1u);
    EXPECT_EQ(a.symmetries_continuous[0].axis, Vec3::UnitY());
    EXPECT_EQ(a.symmetries_continuous[0].offset, Vec3(1, 2, 3));
    EXPECT_TRUE(a.symmetries_discrete.empty());
    put_file(dir / "empty.json", "{}");
    EXPECT_EQ(read_symmetry_annotation(dir / "empty.json").name, "empty");
    // A discrete symmetry with a translation (mm), as BOP allows.
    put_file(dir / "box.json",
             R"({"name": "box", "symmetries_discrete":
                 [[-1, 0, 0, 4, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]})");
    const SymmetryAnnotation box = read_symmetry_annotation(dir / "box.json");
    ASSERT_EQ(box.symmetries_discrete.size(), 1u);
    EXPECT_EQ(box.symmetries_discrete[0].t, Vec3(4, 0, 0));
    EXPECT_EQ(box.symmetries_discrete[0].R, Mat3(Vec3(-1, -1, 1).asDiagonal()));
}

TEST(AnnotationFile, Errors) {
    expect_error("can_001", R"({"name": "can_001", "axis": [0, 0, 1]})", "unknown key 'axis'");
    expect_error("can_001", R"({"name": "can_002"})",
                 "names object 'can_002' but the file is named for 'can_001'");
    expect_error("can_001", R"({"name": 1})", "name is a number, expected a string");
    expect_error("can_001", R"({"note": ["a"]})", "note is an array, expected a string");
    expect_error("can_001", "[]", "expected an annotation object");
    // Not a rotation: a scale, and a mirror (det −1; a mirror is not a pose).
    expect_error("can_001",
                 R"({"symmetries_discrete": [[2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]})",
                 "symmetries_discrete[0] has a 3×3 part that is not a rotation matrix");
    expect_error("can_001",
                 R"({"symmetries_discrete": [[-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]})",
                 "not a rotation matrix");
    expect_error("can_001",
                 R"({"symmetries_discrete": [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]]})",
                 "has the last row [0.0, 0.0, 1.0, 1.0]");
    expect_error("can_001", R"({"symmetries_discrete": [[1, 0, 0]]})", "symmetries_discrete[0]");
    expect_error("can_001",
                 R"({"symmetries_continuous": [{"axis": [0, 0, 0], "offset": [0, 0, 0]}]})",
                 "axis is zero");
    expect_error("can_001", R"({"symmetries_continuous": [{"axis": [0, 0, 1]}]})", "offset");
    expect_error("can_001", R"({"symmetries_continuous": {"axis": [0, 0, 1]}})",
                 "symmetries_continuous is an object");
    // Broken JSON, with where it broke.
    TempDir dir;
    put_file(dir / "can_001.json", R"({"name": "can_001", )");
    try {
        read_symmetry_annotation(dir / "can_001.json");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "can_001.json");
    }
    EXPECT_THROW(read_symmetry_annotation(dir / "missing.json"), Error);
}

// The header promises an error for unknown keys and annotations/schema.json forbids any key
// but axis and offset in a continuous symmetry; a misspelt or invented one is accepted today.
TEST(AnnotationFile, UnknownKeyInAContinuousSymmetryIsAnError) {
    expect_error("can_001",
                 R"({"symmetries_continuous":
                     [{"axis": [0, 0, 1], "offset": [0, 0, 0], "angle_deg": 90}]})",
                 "angle_deg");
}

// BOP's symmetries_discrete lists transforms other than the identity (ObjectInfo says so): an
// identity entry would make an object without symmetries count as discrete (DS).
TEST(AnnotationFile, IdentityIsNotADiscreteSymmetry) {
    TempDir dir;
    put_file(dir / "duck_001.json",
             R"({"symmetries_discrete": [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]})");
    EXPECT_THROW(read_symmetry_annotation(dir / "duck_001.json"), Error);
}

TEST(AnnotationFile, FindReturnsNothingWhenThereIsNoFile) {
    const std::optional<SymmetryAnnotation> can = find_symmetry_annotation(kAnnotations, "can_001");
    ASSERT_TRUE(can.has_value());
    EXPECT_EQ(can->name, "can_001");
    EXPECT_EQ(can->symmetries_continuous.size(), 1u);
    EXPECT_FALSE(find_symmetry_annotation(kAnnotations, "no_such_object").has_value());
    EXPECT_FALSE(find_symmetry_annotation("", "can_001").has_value());
    TempDir empty;
    EXPECT_FALSE(find_symmetry_annotation(empty.path(), "can_001").has_value());
    EXPECT_FALSE(find_symmetry_annotation(empty / "missing", "can_001").has_value());
    // A file that is there but broken is an error, not "no annotation".
    put_file(empty / "can_001.json", "{");
    EXPECT_THROW(find_symmetry_annotation(empty.path(), "can_001"), Error);
}

TEST(AnnotationFile, ApplyReplacesTheObjectsSymmetries) {
    ObjectInfo info;
    info.symmetries_continuous = {ContinuousSymmetry{Vec3::UnitX(), Vec3::Zero()},
                                  ContinuousSymmetry{Vec3::UnitY(), Vec3::Zero()}};
    info.symmetries_discrete = {RigidTransform{}};
    const SymmetryAnnotation can = read_symmetry_annotation(kAnnotations + "/can_001.json");
    apply_symmetry_annotation(can, &info);
    ASSERT_EQ(info.symmetries_continuous.size(), 1u);
    EXPECT_EQ(info.symmetries_continuous[0].axis, Vec3::UnitZ());
    ASSERT_EQ(info.symmetries_discrete.size(), 1u);
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::Continuous);
    apply_symmetry_annotation(read_symmetry_annotation(kAnnotations + "/duck_001.json"), &info);
    EXPECT_TRUE(info.symmetries_continuous.empty());
    EXPECT_TRUE(info.symmetries_discrete.empty());
    EXPECT_EQ(info.symmetry_class(), SymmetryClass::None);
}

}  // namespace
}  // namespace ov9d
