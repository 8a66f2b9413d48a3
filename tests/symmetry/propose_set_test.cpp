// `propose_annotations` over an object set: one `proposed` file per object with the symmetries the
// mesh has, the same bytes on every run and thread count, never over a file a person reviewed or
// a broken one, a broken mesh reported while the others are still written, and nothing but whole
// files left in the folder.
#include "ov9d/symmetry/propose_set.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "../io/io_test_util.h"
#include "../mesh/mesh_test_util.h"
#include "common/error_text.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {
namespace {

namespace fs = std::filesystem;
using io_test::folder_entries;
using io_test::get_file;
using io_test::put_file;
using test::LogCapture;
using test::TempDir;

const std::string kMeshes = std::string(OV9D_TEST_DATA) + "/meshes/";
const std::string kAt = "2026-12-17T02:00:00Z";
const std::string kBy = "ov9d test annotate propose";

// A 40 × 60 × 90 mm box as OBJ text, turned by `R` about its centre: the three 180° turns about
// its own (turned) axes map it onto itself, nothing else does. Six quads: it proposes fast.
std::string box_obj(const Mat3& R = Mat3::Identity()) {
    std::string text;
    char line[128];
    for (int i = 0; i < 8; ++i) {
        const Vec3 p = R * Vec3(i & 1 ? 20 : -20, i & 2 ? 30 : -30, i & 4 ? 45 : -45);
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
        text += line;
    }
    // Vertex 1 + (x bit) + 2 (y bit) + 4 (z bit) is the corner at -/+ along each axis.
    for (const char* face :
         {"f 1 3 4 2\n", "f 5 6 8 7\n", "f 1 2 6 5\n", "f 3 7 8 4\n", "f 1 5 7 3\n", "f 2 4 8 6\n"})
        text += face;
    return text;
}

struct SetObject {
    std::string name;
    std::string file;    // the mesh's file name in the set
    std::string source;  // a file to copy there, or empty: `text` is the file
    std::string text;
    double scale_to_mm = 1;
};

// An object set in `dir`/set, each mesh copied in (a manifest's meshes must be inside its folder).
std::string make_set(const TempDir& dir, const std::vector<SetObject>& objects) {
    std::string manifest = "{\"objects\": [";
    for (size_t i = 0; i < objects.size(); ++i) {
        const SetObject& o = objects[i];
        const std::string mesh = o.name + "/" + o.file;
        put_file(dir / ("set/" + mesh), o.source.empty() ? o.text : get_file(o.source));
        manifest += std::string(i ? ", " : "") + "{\"name\": \"" + o.name + "\", \"mesh\": \"" +
                    mesh + "\", \"scale_to_mm\": " + std::to_string(o.scale_to_mm) + "}";
    }
    return dir.write("set/objectset.json", manifest + "]}");
}

const SetObject kCan{"can_001", "cylinder.stl", kMeshes + "cylinder.stl", "", 15};   // 30×30×120
const SetObject kTeapot{"teapot_001", "teapot.stl", kMeshes + "teapot.stl", "", 3};  // 190×118×88
const SetObject kBox{"box_001", "box.obj", "", box_obj(), 1};

ProposeOptions options_for(const std::string& out_dir, int threads = 0) {
    ProposeOptions o;
    o.out_dir = out_dir;
    o.by = kBy;
    o.at = kAt;
    o.progress = false;
    o.threads = threads;
    return o;
}

// Fewer samples: for the tests of what is written when, not of what is found.
ProposeOptions quick_options_for(const std::string& out_dir, int threads = 0) {
    ProposeOptions o = options_for(out_dir, threads);
    o.settings.scorer.dense_points = 4000;
    o.settings.scorer.query_points = 500;
    return o;
}

const ProposeOutcome& outcome(const ProposeReport& report, const std::string& name) {
    for (const ProposeOutcome& o : report.objects)
        if (o.name == name) return o;
    throw std::runtime_error("no outcome for " + name);
}

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

TEST(ProposeSet, WritesOneProposedFilePerObject) {
    TempDir dir;
    const ObjectSet set = open_object_set(make_set(dir, {kCan, kTeapot, kBox}));
    const std::string out = dir / "annotations";  // not there yet: made
    const ProposeReport report = propose_annotations(set, options_for(out));

    ASSERT_EQ(report.objects.size(), 3u);
    EXPECT_EQ(report.objects[0].name, "can_001");  // the set's order
    EXPECT_EQ(report.objects[1].name, "teapot_001");
    EXPECT_EQ(report.objects[2].name, "box_001");
    EXPECT_EQ(report.count(ProposeResult::Written), 3);
    EXPECT_EQ(report.count(ProposeResult::Kept), 0);
    EXPECT_EQ(report.count(ProposeResult::Failed), 0);
    for (const ProposeOutcome& o : report.objects) {
        SCOPED_TRACE(o.name);
        EXPECT_EQ(o.result, ProposeResult::Written);
        EXPECT_EQ(o.detail, "");
        EXPECT_GT(o.seconds, 0);
        const SymmetryAnnotation a = read_symmetry_annotation(out + "/" + o.name + ".json");
        EXPECT_EQ(a.name, o.name);
        EXPECT_EQ(a.status, AnnotationStatus::Proposed);
        EXPECT_EQ(a.status_by, kBy);
        EXPECT_EQ(a.status_at, kAt);
        EXPECT_EQ(a.revision, 0);
        EXPECT_FALSE(a.approximate);
        EXPECT_EQ(a.symmetry_class(), o.proposal.symmetry_class);  // the file is the proposal
        EXPECT_EQ(a.symmetries_discrete.size(), o.proposal.symmetries_discrete.size());
        EXPECT_EQ(a.symmetries_continuous.size(), o.proposal.symmetries_continuous.size());
        EXPECT_TRUE(starts_with(a.note, "proposed: ")) << a.note;
        ASSERT_TRUE(a.proposal.has_value());
        EXPECT_EQ(a.proposal->by, kBy);
        EXPECT_EQ(a.proposal->axes.size(), o.proposal.axes.size());
        EXPECT_GT(a.proposal->shape_floor, 0);
    }

    // The can (tests/data/meshes/README.md): continuous about z, and the flip that swaps its
    // ends, through its centre (the model frame's origin).
    const SymmetryAnnotation can = read_symmetry_annotation(out + "/can_001.json");
    EXPECT_EQ(can.symmetry_class(), SymmetryClass::Continuous);
    ASSERT_EQ(can.symmetries_continuous.size(), 1u);
    EXPECT_EQ(can.symmetries_continuous[0].axis, Vec3::UnitZ());
    EXPECT_LT(can.symmetries_continuous[0].offset.norm(), 1e-3);
    ASSERT_EQ(can.symmetries_discrete.size(), 1u);
    const RigidTransform& flip = can.symmetries_discrete[0];
    EXPECT_NEAR((flip.R * Vec3::UnitZ()).z(), -1, 1e-9) << flip.R;
    EXPECT_NEAR(rotation_angle(flip.R), M_PI, 1e-9);
    EXPECT_LT(flip.t.norm(), 1e-3);
    ASSERT_EQ(can.proposal->axes.size(), 2u);  // the continuous axis, then the flip's
    EXPECT_EQ(can.proposal->axes[0].order, 0);
    EXPECT_EQ(can.proposal->axes[0].axis, Vec3::UnitZ());
    EXPECT_LE(can.proposal->axes[0].shape_score, 0.001);  // exact: at most ProposalSettings'
    EXPECT_EQ(can.proposal->axes[1].order, 2);
    EXPECT_NEAR(can.proposal->axes[1].axis.z(), 0, 1e-9);
    EXPECT_FALSE(can.proposal->texture_breaks);  // untextured

    // The teapot: mirror symmetric only. Its nearest miss is the 180° turn about the lid's axis
    // (the body maps, spout and handle do not); whatever it was, it was worse than approximate.
    const SymmetryAnnotation teapot = read_symmetry_annotation(out + "/teapot_001.json");
    EXPECT_EQ(teapot.symmetry_class(), SymmetryClass::None);
    EXPECT_TRUE(teapot.symmetries_discrete.empty());
    EXPECT_TRUE(teapot.symmetries_continuous.empty());
    EXPECT_TRUE(teapot.proposal->axes.empty());
    EXPECT_EQ(teapot.note, "proposed: no rotation maps the surface onto itself");
    EXPECT_GT(teapot.proposal->nearest_rejected_shape, 0.001);
    EXPECT_LT(teapot.proposal->nearest_rejected_shape, 1);  // something was tried and scored

    // The box: the three 180° turns about x, y and z.
    const SymmetryAnnotation box = read_symmetry_annotation(out + "/box_001.json");
    EXPECT_EQ(box.symmetry_class(), SymmetryClass::Discrete);
    ASSERT_EQ(box.symmetries_discrete.size(), 3u);
    for (const RigidTransform& T : box.symmetries_discrete) {
        EXPECT_TRUE(T.R.isApprox(Mat3(T.R.diagonal().asDiagonal()), 1e-9)) << T.R;
        EXPECT_NEAR(T.R.trace(), -1, 1e-9) << T.R;  // a half turn
    }

    // Only whole files: no temporary left beside them.
    EXPECT_EQ(folder_entries(out),
              (std::vector<std::string>{"box_001.json", "can_001.json", "teapot_001.json"}));
}

TEST(ProposeSet, SameBytesOnEveryRunAndThreadCount) {
    TempDir dir;
    const ObjectSet set = open_object_set(make_set(dir, {kBox, kTeapot}));
    propose_annotations(set, quick_options_for(dir / "one", 1));
    const std::string box = get_file(dir / "one/box_001.json");
    const std::string teapot = get_file(dir / "one/teapot_001.json");
    ASSERT_FALSE(box.empty());
    ASSERT_FALSE(teapot.empty());
    // Again over its own files (still `proposed`, so replaced): the same proposal, one revision
    // on (a page that loaded the old one cannot accept the new one unseen).
    const ProposeReport again = propose_annotations(set, quick_options_for(dir / "one", 1));
    EXPECT_EQ(again.count(ProposeResult::Written), 2);
    auto next_revision = [](std::string text) {
        const std::string from = "\"revision\": 0,", to = "\"revision\": 1,";
        const size_t at = text.find(from);
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return text;
    };
    EXPECT_EQ(get_file(dir / "one/box_001.json"), next_revision(box));
    EXPECT_EQ(get_file(dir / "one/teapot_001.json"), next_revision(teapot));
    // Two threads: the same bytes.
    propose_annotations(set, quick_options_for(dir / "two", 2));
    EXPECT_EQ(get_file(dir / "two/box_001.json"), box);
    EXPECT_EQ(get_file(dir / "two/teapot_001.json"), teapot);
    EXPECT_EQ(folder_entries(dir / "one"), folder_entries(dir / "two"));
    // A different time is a different file: `at` is what makes the bytes, not the clock.
    ProposeOptions later = quick_options_for(dir / "later", 1);
    later.at = "2027-01-01T00:00:00Z";
    propose_annotations(set, later);
    EXPECT_NE(get_file(dir / "later/box_001.json"), box);
    EXPECT_EQ(read_symmetry_annotation(dir / "later/box_001.json").status_at, later.at);
}

TEST(ProposeSet, NeverOverwritesAReviewedFile) {
    TempDir dir;
    const ObjectSet set = open_object_set(make_set(dir, {kCan, kTeapot, kBox}));
    const std::string out = dir / "annotations";
    // The can: accepted by a person. The teapot: hand-written, without a status. The box: an
    // old proposal (wrongly none), still unreviewed.
    SymmetryAnnotation can;
    can.name = "can_001";
    can.symmetries_continuous = {{Vec3::UnitZ(), Vec3::Zero()}};
    can.status = AnnotationStatus::Accepted;
    can.status_by = "ana";
    can.status_at = "2026-12-16T10:00:00Z";
    can.revision = 2;
    fs::create_directories(out);
    write_symmetry_annotation(out + "/can_001.json", can);
    const std::string can_bytes = get_file(out + "/can_001.json");
    const std::string teapot_bytes =
        get_file(std::string(OV9D_SOURCE_DIR) + "/annotations/teapot_001.json");
    put_file(out + "/teapot_001.json", teapot_bytes);
    put_file(out + "/box_001.json",
             R"({"name": "box_001", "status": "proposed", "note": "an old proposal"})");

    const ProposeReport report = propose_annotations(set, quick_options_for(out));
    EXPECT_EQ(report.count(ProposeResult::Kept), 2);
    EXPECT_EQ(report.count(ProposeResult::Written), 1);
    EXPECT_EQ(outcome(report, "can_001").result, ProposeResult::Kept);
    EXPECT_EQ(outcome(report, "can_001").detail, "status accepted by ana");
    EXPECT_EQ(outcome(report, "teapot_001").result, ProposeResult::Kept);
    EXPECT_EQ(outcome(report, "teapot_001").detail, "status accepted");
    EXPECT_EQ(get_file(out + "/can_001.json"), can_bytes);
    EXPECT_EQ(get_file(out + "/teapot_001.json"), teapot_bytes);
    // The stale proposal was replaced by the box's.
    EXPECT_EQ(outcome(report, "box_001").result, ProposeResult::Written);
    const SymmetryAnnotation box = read_symmetry_annotation(out + "/box_001.json");
    EXPECT_EQ(box.symmetry_class(), SymmetryClass::Discrete);
    EXPECT_EQ(box.status_at, kAt);
    EXPECT_NE(box.note, "an old proposal");

    // Rejected and edited are reviews too.
    for (const char* status : {"rejected", "edited"}) {
        SCOPED_TRACE(status);
        const std::string text =
            std::string(R"({"name": "box_001", "status": ")") + status + R"(", "status_by": "bo"})";
        put_file(out + "/box_001.json", text);
        const ProposeReport r = propose_annotations(set, quick_options_for(out));
        EXPECT_EQ(outcome(r, "box_001").result, ProposeResult::Kept);
        EXPECT_EQ(outcome(r, "box_001").detail, std::string("status ") + status + " by bo");
        EXPECT_EQ(get_file(out + "/box_001.json"), text);
    }
    EXPECT_EQ(folder_entries(out),
              (std::vector<std::string>{"box_001.json", "can_001.json", "teapot_001.json"}));
}

TEST(ProposeSet, KeepsAFileItCannotRead) {
    TempDir dir;
    const ObjectSet set = open_object_set(make_set(dir, {kBox}));
    const std::string out = dir / "annotations";
    // Somebody's unfinished edit, a file naming another object, a misspelt key: each may hold
    // a person's work, so none is replaced.
    for (const std::string& text :
         {std::string(R"({"name": "box_001", "status": "acc)"),
          std::string(R"({"name": "box_002", "status": "proposed"})"),
          std::string(R"({"name": "box_001", "status": "proposed", "notes": "x"})")}) {
        SCOPED_TRACE(text);
        put_file(out + "/box_001.json", text);
        const ProposeReport report = propose_annotations(set, quick_options_for(out));
        ASSERT_EQ(report.objects.size(), 1u);
        const ProposeOutcome& box = report.objects[0];
        EXPECT_EQ(box.result, ProposeResult::Kept);
        EXPECT_TRUE(starts_with(box.detail, "unreadable")) << box.detail;
        // The detail says what is wrong with which file.
        EXPECT_NE(box.detail.find(out + "/box_001.json"), std::string::npos) << box.detail;
        EXPECT_EQ(get_file(out + "/box_001.json"), text);
        EXPECT_EQ(folder_entries(out), std::vector<std::string>{"box_001.json"});
    }
}

TEST(ProposeSet, ABrokenMeshFailsAloneAndTheOthersAreWritten) {
    TempDir dir;
    const SetObject garbage{"broken_001", "garbage.stl", "", "solid x\n\x01\x02\x03 not a mesh", 1};
    const SetObject empty{"empty_002", "empty.obj",
                          std::string(OV9D_TEST_DATA) + "/assimp_invalid/empty.obj", "", 1};
    const ObjectSet set = open_object_set(make_set(dir, {kBox, empty, garbage, kTeapot}));
    const std::string out = dir / "annotations";
    LogCapture log;
    const ProposeReport report = propose_annotations(set, quick_options_for(out));
    ASSERT_EQ(report.objects.size(), 4u);
    EXPECT_EQ(report.count(ProposeResult::Written), 2);
    EXPECT_EQ(report.count(ProposeResult::Failed), 2);
    EXPECT_EQ(report.count(ProposeResult::Kept), 0);
    EXPECT_EQ(outcome(report, "box_001").result, ProposeResult::Written);
    EXPECT_EQ(outcome(report, "teapot_001").result, ProposeResult::Written);
    const ProposeOutcome& broken = outcome(report, "broken_001");
    EXPECT_EQ(broken.result, ProposeResult::Failed);
    const std::string broken_path = dir / "set/broken_001/garbage.stl";
    EXPECT_TRUE(starts_with(broken.detail, broken_path + ": ")) << broken.detail;
    const ProposeOutcome& none = outcome(report, "empty_002");
    EXPECT_EQ(none.result, ProposeResult::Failed);
    EXPECT_EQ(none.detail, dir / "set/empty_002/empty.obj" + ": mesh file is empty");
    // One warning each, naming the mesh and the object.
    EXPECT_TRUE(log.contains("warning: " + broken_path + ": no symmetry proposal for broken_001"))
        << log.joined();
    EXPECT_TRUE(log.contains("no symmetry proposal for empty_002: mesh file is empty"))
        << log.joined();
    // No file for the failed ones; whole files for the others.
    EXPECT_EQ(folder_entries(out), (std::vector<std::string>{"box_001.json", "teapot_001.json"}));
    EXPECT_EQ(read_symmetry_annotation(out + "/teapot_001.json").status,
              AnnotationStatus::Proposed);
}

TEST(ProposeSet, RefusesANegativeThreadCount) {
    TempDir dir;
    const ObjectSet set = open_object_set(make_set(dir, {kBox}));
    EXPECT_EQ(test::error_of([&] { propose_annotations(set, options_for(dir / "out", -1)); }),
              "--jobs: must be 0 (all cores) or more");
    EXPECT_FALSE(fs::exists(dir / "out"));
}

// A review that changes nothing must not change the file: what the proposer wrote reads back as
// the values it wrote, so saving it again gives the same bytes. Off the model axes the
// proposer's axes are rounded to 1e-9, which leaves them unit only to ~1e-10; the reader makes
// them unit again, and the save writes those 17-digit values instead.
TEST(ProposeSet, AProposalSavedAgainUnchangedKeepsItsBytes) {
    TempDir dir;
    const Mat3 R = Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const ObjectSet set =
        open_object_set(make_set(dir, {{"box_002", "box.obj", "", box_obj(R), 1}}));
    const std::string out = dir / "annotations";
    const ProposeReport report = propose_annotations(set, quick_options_for(out));
    ASSERT_EQ(report.count(ProposeResult::Written), 1);
    const std::string written = get_file(out + "/box_002.json");
    const SymmetryAnnotation a = read_symmetry_annotation(out + "/box_002.json");
    EXPECT_EQ(a.symmetry_class(), SymmetryClass::Discrete);
    write_symmetry_annotation(out + "/box_002.json", a);
    EXPECT_EQ(get_file(out + "/box_002.json"), written);
}

}  // namespace
}  // namespace ov9d
