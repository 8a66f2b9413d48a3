// Export and import of annotations: only a person's verdict reaches models_info.json and cutoop's
// metadata, objects are numbered in the set's order, what a SymLabel cannot say is reported, and
// imported labels become proposals that never replace a reviewed file.
#include "ov9d/symmetry/annotation_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/temp_dir.h"
#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/symmetry/cutoop_label.h"

namespace ov9d {
namespace {

using test::TempDir;

const std::string kMeshes = std::string(OV9D_TEST_DATA) + "/meshes/";

ObjectSet four_cylinders() {
    ObjectSet set;
    for (const char* name : {"accepted_001", "rejected_001", "proposed_001", "missing_001"})
        set.objects.push_back({name, "cylinder", "cylinder.stl", kMeshes + "cylinder.stl", {}, ""});
    return set;
}

SymmetryAnnotation can(const std::string& name, AnnotationStatus status) {
    SymmetryAnnotation a;
    a.name = name;
    a.status = status;
    a.symmetries_continuous.push_back({Vec3::UnitZ(), Vec3::Zero()});
    a.symmetries_discrete.push_back({Vec3(1, -1, -1).asDiagonal().toDenseMatrix(), Vec3::Zero()});
    return a;
}

// Annotations for the four: one accepted, one rejected, one still proposed, one without a file.
std::string annotations(const TempDir& dir) {
    const std::string folder = dir / "annotations";
    make_folders(folder);
    write_symmetry_annotation(folder + "/accepted_001.json",
                              can("accepted_001", AnnotationStatus::Accepted));
    write_symmetry_annotation(folder + "/rejected_001.json",
                              can("rejected_001", AnnotationStatus::Rejected));
    write_symmetry_annotation(folder + "/proposed_001.json",
                              can("proposed_001", AnnotationStatus::Proposed));
    return folder;
}

TEST(AnnotationExport, ModelsInfoHoldsOnlyReviewedSymmetriesInTheSetsOrder) {
    TempDir dir;
    const std::string out = dir / "models_info.json";
    const ExportReport report = export_models_info(annotations(dir), four_cylinders(), out);
    ASSERT_EQ(report.objects.size(), 4u);
    EXPECT_EQ(report.objects[0].state, ExportState::Exported);
    EXPECT_EQ(report.objects[1].state, ExportState::Rejected);
    EXPECT_EQ(report.objects[2].state, ExportState::Unreviewed);
    EXPECT_EQ(report.objects[3].state, ExportState::Missing);
    const ModelsInfo info = read_models_info(out);
    ASSERT_EQ(info.size(), 4u);
    EXPECT_EQ(info.at(1).symmetries_continuous.size(), 1u);
    EXPECT_EQ(info.at(1).symmetries_discrete.size(), 1u);
    for (int id : {2, 3, 4}) {
        EXPECT_TRUE(info.at(id).symmetries_continuous.empty()) << id;
        EXPECT_TRUE(info.at(id).symmetries_discrete.empty()) << id;
    }
    // The extents are the mesh's (cylinder.stl: 2 × 2 × 8).
    EXPECT_NEAR(info.at(1).bbox_size_mm.z(), 8, 1e-6);
    EXPECT_NEAR(info.at(1).diameter_mm, std::sqrt(4.0 + 64.0), 0.01);
}

TEST(AnnotationExport, CutoopMetadataLabelsEachObject) {
    TempDir dir;
    const std::string out = dir / "obj_meta.json";
    export_cutoop(annotations(dir), four_cylinders(), out);
    const Json meta = read_json(out);
    ASSERT_EQ(meta["instance_dict"].size(), 4u);
    const Json& accepted = meta["instance_dict"]["accepted_001"];
    EXPECT_EQ(cutoop_label_from_json(accepted["tag"]["symmetry"], out, "").name(), "z-cylinder");
    EXPECT_EQ(accepted["class_name"], "cylinder");
    EXPECT_NEAR(accepted["dimensions"][2].get<double>(), 0.008, 1e-9);  // metres
    EXPECT_EQ(
        cutoop_label_from_json(meta["instance_dict"]["proposed_001"]["tag"]["symmetry"], out, "")
            .name(),
        "none");
    ASSERT_EQ(meta["class_list"].size(), 1u);
    EXPECT_EQ(meta["class_list"][0]["instance_ids"].size(), 4u);
}

TEST(AnnotationImport, LabelsBecomeProposalsAndReviewedFilesStay) {
    TempDir dir;
    const std::string folder = annotations(dir);
    const std::string before = read_file(folder + "/accepted_001.json");
    dir.write("labels.json",
              R"({"accepted_001": {"any": false, "x": "none", "y": "none", "z": "quarter"},
                                 "proposed_001": {"any": false, "x": "half", "y": "half", "z": "any"},
                                 "box_001": {"any": false, "x": "half", "y": "half", "z": "half"}})");
    const std::vector<ImportEntry> entries =
        import_cutoop(dir / "labels.json", folder, "cutoop import", "2026-12-17T02:00:00Z");
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_FALSE(entries[0].written);  // accepted_001: a person's verdict stays
    EXPECT_EQ(entries[0].detail, "kept: status accepted");
    EXPECT_EQ(read_file(folder + "/accepted_001.json"), before);
    const SymmetryAnnotation box = read_symmetry_annotation(folder + "/box_001.json");
    EXPECT_EQ(box.status, AnnotationStatus::Proposed);
    EXPECT_EQ(box.symmetries_discrete.size(), 3u);
    const SymmetryAnnotation cylinder = read_symmetry_annotation(folder + "/proposed_001.json");
    EXPECT_EQ(cylinder.symmetries_continuous.size(), 1u);
    EXPECT_EQ(cylinder.symmetries_discrete.size(), 1u);
    EXPECT_EQ(cylinder.status_by, "cutoop import");
    // A name that would climb out of the folder or be absolute: refused, nothing written.
    for (const char* hostile :
         {R"({"../escape": {"any": true}})", R"({"/tmp/ov9d_abs": {"any": true}})"}) {
        dir.write("hostile.json", hostile);
        EXPECT_THROW(
            import_cutoop(dir / "hostile.json", folder, "cutoop import", "2026-12-17T02:00:00Z"),
            Error);
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "escape.json"));
    EXPECT_FALSE(std::filesystem::exists("/tmp/ov9d_abs.json"));
    // An unreadable file there is somebody's: kept and reported, the others still imported.
    dir.write("annotations/broken_001.json", "{not json");
    dir.write("two.json", R"({"broken_001": {"any": true}, "fresh_001": {"z": "half"}})");
    const std::vector<ImportEntry> two =
        import_cutoop(dir / "two.json", folder, "cutoop import", "2026-12-17T02:00:00Z");
    ASSERT_EQ(two.size(), 2u);
    EXPECT_FALSE(two[0].written);
    EXPECT_EQ(two[0].detail.rfind("kept: unreadable", 0), 0u) << two[0].detail;
    EXPECT_TRUE(two[1].written);
    // A label that is not one: an error naming the file and the object.
    dir.write("bad.json", R"({"mug_001": {"any": false, "x": "third"}})");
    try {
        import_cutoop(dir / "bad.json", folder, "cutoop import", "2026-12-17T02:00:00Z");
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "bad.json");
        EXPECT_NE(e.reason().find("'third'"), std::string::npos) << e.reason();
    }
}

TEST(ReviewedSymmetries, DatasetsUseOnlyAPersonsVerdictAndSayWhenNot) {
    TempDir dir;
    const std::string folder = annotations(dir);
    std::vector<std::string> warnings;
    const LogSink previous =
        set_log_sink([&](const std::string& line) { warnings.push_back(line); });
    ObjectInfo accepted, rejected, proposed, missing;
    apply_reviewed_annotation_file(folder, "accepted_001", &accepted);
    apply_reviewed_annotation_file(folder, "rejected_001", &rejected);
    apply_reviewed_annotation_file(folder, "proposed_001", &proposed);
    apply_reviewed_annotation_file(folder, "missing_001", &missing);
    set_log_sink(previous);
    EXPECT_EQ(accepted.symmetry_class(), SymmetryClass::Continuous);
    EXPECT_EQ(rejected.symmetry_class(), SymmetryClass::None);
    EXPECT_EQ(proposed.symmetry_class(), SymmetryClass::None);
    EXPECT_EQ(missing.symmetry_class(), SymmetryClass::None);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("rejected_001.json: symmetries not used: rejected"),
              std::string::npos)
        << warnings[0];
    EXPECT_NE(
        warnings[1].find("proposed_001.json: symmetries not used: a proposal nobody has reviewed"),
        std::string::npos)
        << warnings[1];
}

}  // namespace
}  // namespace ov9d
