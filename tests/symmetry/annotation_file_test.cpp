// Symmetry annotation files: the shipped annotations read as they say, and every malformed file
// is an ov9d::Error naming it; a missing annotation is no annotation; the review state and the
// proposal survive a save; annotations/schema.json lists exactly the keys the files hold.
#include "ov9d/symmetry/annotation_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "../io/io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::get_file;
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

// Every field away from its default, with values a file holds exactly (the reader normalises
// axes, so these are unit to the last bit).
SymmetryAnnotation full_annotation() {
    SymmetryAnnotation a;
    a.name = "mug_007";
    RigidTransform flip;
    flip.R = Vec3(1, -1, -1).asDiagonal();
    flip.t = Vec3(0, 0.5, -2.25);
    a.symmetries_discrete = {flip};
    a.symmetries_continuous = {{Vec3(0, 0.6, -0.8), Vec3(1.5, -2, 3.125)}};
    a.note = "a person's words, with ünïcode and \"quotes\"";
    a.approximate = true;
    a.status = AnnotationStatus::Edited;
    a.status_by = "ana";
    a.status_at = "2026-12-17T02:00:00Z";
    a.revision = 41;
    ProposalRecord p;
    p.axes.push_back(
        {Vec3(0, 0.6, -0.8), Vec3(1.5, -2, 3.125), 0, 0.00012346, 0.0005, 0.0123, true, false});
    p.axes.push_back({Vec3(0.28, 0.96, 0), Vec3(-0.001, 0, 7), 2, 0.0031, 0, 0.25, false, true});
    p.texture_breaks = true;
    p.nearest_rejected_shape = 0.018734;
    p.shape_floor = 0.0029876;
    p.by = "ov9d 9.9.9 annotate propose";
    a.proposal = p;
    return a;
}

void expect_same(const SymmetryAnnotation& want, const SymmetryAnnotation& got) {
    EXPECT_EQ(got.name, want.name);
    ASSERT_EQ(got.symmetries_discrete.size(), want.symmetries_discrete.size());
    for (size_t i = 0; i < want.symmetries_discrete.size(); ++i) {
        EXPECT_EQ(got.symmetries_discrete[i].R, want.symmetries_discrete[i].R);
        EXPECT_EQ(got.symmetries_discrete[i].t, want.symmetries_discrete[i].t);
    }
    ASSERT_EQ(got.symmetries_continuous.size(), want.symmetries_continuous.size());
    for (size_t i = 0; i < want.symmetries_continuous.size(); ++i) {
        EXPECT_EQ(got.symmetries_continuous[i].axis, want.symmetries_continuous[i].axis);
        EXPECT_EQ(got.symmetries_continuous[i].offset, want.symmetries_continuous[i].offset);
    }
    EXPECT_EQ(got.note, want.note);
    EXPECT_EQ(got.approximate, want.approximate);
    EXPECT_EQ(got.status, want.status);
    EXPECT_EQ(got.status_by, want.status_by);
    EXPECT_EQ(got.status_at, want.status_at);
    EXPECT_EQ(got.revision, want.revision);
    EXPECT_EQ(got.symmetry_class(), want.symmetry_class());
    ASSERT_EQ(got.proposal.has_value(), want.proposal.has_value());
    if (!want.proposal) return;
    const ProposalRecord &w = *want.proposal, &g = *got.proposal;
    ASSERT_EQ(g.axes.size(), w.axes.size());
    for (size_t i = 0; i < w.axes.size(); ++i) {
        SCOPED_TRACE("proposal axis " + std::to_string(i));
        EXPECT_EQ(g.axes[i].axis, w.axes[i].axis);
        EXPECT_EQ(g.axes[i].offset_mm, w.axes[i].offset_mm);
        EXPECT_EQ(g.axes[i].order, w.axes[i].order);
        EXPECT_EQ(g.axes[i].shape_score, w.axes[i].shape_score);
        EXPECT_EQ(g.axes[i].far_score, w.axes[i].far_score);
        EXPECT_EQ(g.axes[i].color_score, w.axes[i].color_score);
        EXPECT_EQ(g.axes[i].approximate, w.axes[i].approximate);
        EXPECT_EQ(g.axes[i].texture_breaks, w.axes[i].texture_breaks);
    }
    EXPECT_EQ(g.texture_breaks, w.texture_breaks);
    EXPECT_EQ(g.nearest_rejected_shape, w.nearest_rejected_shape);
    EXPECT_EQ(g.shape_floor, w.shape_floor);
    EXPECT_EQ(g.by, w.by);
}

TEST(AnnotationFile, EveryFieldSurvivesASave) {
    TempDir dir;
    const SymmetryAnnotation want = full_annotation();
    ASSERT_EQ(want.symmetry_class(), SymmetryClass::Continuous);
    write_symmetry_annotation(dir / "mug_007.json", want);
    const SymmetryAnnotation got = read_symmetry_annotation(dir / "mug_007.json");
    expect_same(want, got);
    // What was read saves to the same bytes: a review that changes nothing changes no byte.
    std::filesystem::create_directory(dir / "again");
    write_symmetry_annotation(dir / "again/mug_007.json", got);
    EXPECT_EQ(get_file(dir / "again/mug_007.json"), get_file(dir / "mug_007.json"));
    // The class is written for people and other tools, and is what the lists make.
    const Json json = read_json(dir / "mug_007.json");
    EXPECT_EQ(json.at("class"), "continuous");
    EXPECT_EQ(json.at("status"), "edited");
    EXPECT_EQ(json.at("revision"), 41);
    // The atomic write left nothing else behind.
    EXPECT_EQ(io_test::folder_entries(dir.path()),
              (std::vector<std::string>{"again", "mug_007.json"}));
}

TEST(AnnotationFile, DefaultsSurviveASaveToo) {
    TempDir dir;
    SymmetryAnnotation want;
    want.name = "duck_009";
    want.status = AnnotationStatus::Rejected;
    write_symmetry_annotation(dir / "duck_009.json", want);
    const SymmetryAnnotation got = read_symmetry_annotation(dir / "duck_009.json");
    expect_same(want, got);
    EXPECT_EQ(read_json(dir / "duck_009.json").at("class"), "none");
    // An empty proposal (an asymmetric object's: no axes) is still a proposal.
    want.proposal = ProposalRecord{};
    want.proposal->nearest_rejected_shape = 0.02;
    write_symmetry_annotation(dir / "duck_009.json", want);
    expect_same(want, read_symmetry_annotation(dir / "duck_009.json"));
}

TEST(AnnotationFile, AFileWithoutStatusIsAcceptedHandWritten) {
    TempDir dir;
    put_file(dir / "can_004.json",
             R"({"name": "can_004", "symmetries_continuous": [{"axis": [0, 0, 1],
                 "offset": [0, 0, 0]}]})");
    const SymmetryAnnotation a = read_symmetry_annotation(dir / "can_004.json");
    EXPECT_EQ(a.status, AnnotationStatus::Accepted);
    EXPECT_EQ(a.status_by, "");
    EXPECT_EQ(a.status_at, "");
    EXPECT_EQ(a.revision, 0);
    EXPECT_FALSE(a.approximate);
    EXPECT_FALSE(a.proposal.has_value());
    // A JSON null is absent too.
    put_file(dir / "can_005.json", R"({"status": null, "revision": null})");
    EXPECT_EQ(read_symmetry_annotation(dir / "can_005.json").status, AnnotationStatus::Accepted);
    // Each status name reads as itself.
    for (AnnotationStatus s : {AnnotationStatus::Proposed, AnnotationStatus::Accepted,
                               AnnotationStatus::Rejected, AnnotationStatus::Edited}) {
        put_file(dir / "can_006.json",
                 std::string(R"({"status": ")") + annotation_status_name(s) + "\"}");
        EXPECT_EQ(read_symmetry_annotation(dir / "can_006.json").status, s)
            << annotation_status_name(s);
    }
}

TEST(AnnotationFile, ReviewStateErrors) {
    expect_error("can_001", R"({"status": "done"})",
                 "status 'done' is none of proposed, accepted, rejected, edited");
    expect_error("can_001", R"({"status": "Accepted"})", "status 'Accepted' is none of");
    expect_error("can_001", R"({"status": 1})", "status is a number, expected a string");
    expect_error("can_001", R"({"class": "continuous"})",
                 "class says 'continuous' but the symmetries listed make it 'none'");
    expect_error("can_001",
                 R"({"class": "discrete",
                     "symmetries_continuous": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}],
                     "symmetries_discrete": [[1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]]})",
                 "class says 'discrete' but the symmetries listed make it 'continuous'");
    expect_error("can_001", R"({"class": "round"})",
                 "class is 'round', expected none, discrete or continuous");
    // The paper's short names are for reports; files use the schema's words.
    expect_error("can_001", R"({"class": "CS"})",
                 "class is 'CS', expected none, discrete or continuous");
    expect_error("can_001", R"({"revision": -1})", "revision is negative");
    expect_error("can_001", R"({"revision": 1.5})", "revision");
    expect_error("can_001", R"({"approximate": "yes"})", "approximate");
    expect_error("can_001", R"({"status_at": 20261217})", "status_at is a number");
}

TEST(AnnotationFile, ProposalErrorsNameTheirPath) {
    expect_error(
        "can_001",
        R"({"proposal": {"axes": [{"axis": [0, 0, 1], "offset": [0, 0, 0], "order": 1}]}})",
        "proposal.axes[0].order is 1, expected 0 (continuous) or 2 or more");
    expect_error("can_001",
                 R"({"proposal": {"axes": [{"axis": [0, 0, 1], "offset": [0, 0, 0], "order": 0},
                                           {"axis": [0, 0, 0], "offset": [0, 0, 0], "order": 2}]}})",
                 "proposal.axes[1].axis is zero");
    expect_error("can_001", R"({"proposal": {"axes": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}]}})",
                 "proposal.axes[0].order");
    // A misspelt key is reported with its path and the key it likely means.
    expect_error("can_001", R"({"proposal": {"axes": [], "shape_flor": 0.003}})",
                 "unknown key 'proposal.shape_flor' (did you mean 'proposal.shape_floor'?)");
    expect_error("can_001",
                 R"({"proposal": {"axes": [{"axis": [0, 0, 1], "offset": [0, 0, 0], "order": 0,
                                            "shape_scor": 0.001}]}})",
                 "proposal.axes[0].shape_scor");
    expect_error("can_001", R"({"proposal": [1]})", "proposal is an array");
}

// Names the schema lists at `properties` of `schema` (a JSON Schema object).
std::set<std::string> schema_keys(const Json& schema) {
    std::set<std::string> keys;
    for (const auto& [key, value] : schema.at("properties").items()) keys.insert(key);
    return keys;
}

std::set<std::string> object_keys(const Json& object) {
    std::set<std::string> keys;
    for (const auto& [key, value] : object.items()) keys.insert(key);
    return keys;
}

const Json& schema() {
    static const Json json = Json::parse(get_file(kAnnotations + "/schema.json"));
    return json;
}

// The schema and the files cannot drift: every key of every shipped annotation is one the
// schema lists.
TEST(AnnotationFile, EveryShippedAnnotationUsesOnlyTheSchemasKeys) {
    const std::set<std::string> allowed = schema_keys(schema());
    EXPECT_EQ(schema().at("additionalProperties"), false);
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kAnnotations)) {
        if (entry.path().extension() != ".json" || entry.path().stem() == "schema") continue;
        SCOPED_TRACE(entry.path().string());
        const Json json = Json::parse(get_file(entry.path().string()));
        ASSERT_TRUE(json.is_object());
        for (const auto& [key, value] : json.items())
            EXPECT_TRUE(allowed.count(key)) << "key '" << key << "' is not in schema.json";
        ++n;
    }
    EXPECT_GE(n, 4);
}

// The writer and the schema name the same keys, at the top, in the proposal and in its axes (a
// full annotation writes every key there is), and the same enum values.
TEST(AnnotationFile, SchemaListsExactlyTheKeysTheWriterWrites) {
    const Json written = to_json(full_annotation());
    EXPECT_EQ(object_keys(written), schema_keys(schema()));
    const Json& proposal = schema().at("properties").at("proposal");
    EXPECT_EQ(proposal.at("additionalProperties"), false);
    EXPECT_EQ(object_keys(written.at("proposal")), schema_keys(proposal));
    const Json& axis = proposal.at("properties").at("axes").at("items");
    EXPECT_EQ(axis.at("additionalProperties"), false);
    EXPECT_EQ(object_keys(written.at("proposal").at("axes").at(0)), schema_keys(axis));

    std::vector<std::string> statuses;
    for (AnnotationStatus s : {AnnotationStatus::Proposed, AnnotationStatus::Accepted,
                               AnnotationStatus::Rejected, AnnotationStatus::Edited})
        statuses.push_back(annotation_status_name(s));
    EXPECT_EQ(schema().at("properties").at("status").at("enum").get<std::vector<std::string>>(),
              statuses);
    std::vector<std::string> classes;
    for (SymmetryClass c :
         {SymmetryClass::None, SymmetryClass::Discrete, SymmetryClass::Continuous})
        classes.push_back(symmetry_class_name(c));
    EXPECT_EQ(schema().at("properties").at("class").at("enum").get<std::vector<std::string>>(),
              classes);
    // Every property says what it means.
    for (const Json* level : {&schema(), &proposal, &axis})
        for (const auto& [key, value] : level->at("properties").items())
            EXPECT_TRUE(value.contains("description")) << key << " has no description";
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
