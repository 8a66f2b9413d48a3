// `ov9d annotate export` and `import` end to end: the shipped (reviewed) annotations of the
// example objects out to models_info.json and cutoop metadata, back in as proposals, and the
// one-line errors of a wrong command line.
#include <gtest/gtest.h>

#include <string>

#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/symmetry/annotation_file.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

const std::string kExamples = std::string(OV9D_SOURCE_DIR) + "/examples/objects";
const std::string kAnnotations = std::string(OV9D_SOURCE_DIR) + "/annotations";

TEST(CliAnnotateExport, ShippedAnnotationsToModelsInfoAndCutoopAndBack) {
    const std::string dir = make_temp_dir("annotate_export");
    const CliResult mi = run_ov9d("annotate export " + kAnnotations + " --objects " + kExamples +
                                  " --to " + dir + "/models_info.json");
    ASSERT_EQ(mi.exit_code, 0) << mi.err;
    EXPECT_NE(mi.out.find("obj 2    can_001                  exported   continuous"),
              std::string::npos)
        << mi.out;
    EXPECT_NE(mi.out.find(
                  "4 exported, 0 rejected (no symmetries), 0 unreviewed, 0 without an annotation"),
              std::string::npos)
        << mi.out;
    const ModelsInfo info = read_models_info(dir + "/models_info.json");
    EXPECT_EQ(info.at(2).symmetries_continuous.size(), 1u);  // can_001, the set's second
    const CliResult cu = run_ov9d("annotate export " + kAnnotations + " --objects " + kExamples +
                                  " --cutoop " + dir + "/meta.json");
    ASSERT_EQ(cu.exit_code, 0) << cu.err;
    const CliResult im =
        run_ov9d("annotate import --cutoop " + dir + "/meta.json --out " + dir + "/back");
    ASSERT_EQ(im.exit_code, 0) << im.err;
    EXPECT_NE(im.out.find("can_001                  z-cylinder"), std::string::npos) << im.out;
    EXPECT_NE(im.out.find("4 proposals imported, 0 kept (reviewed or unreadable)"), std::string::npos) << im.out;
    const SymmetryAnnotation can = read_symmetry_annotation(dir + "/back/can_001.json");
    EXPECT_EQ(can.status, AnnotationStatus::Proposed);
    EXPECT_EQ(can.symmetry_class(), SymmetryClass::Continuous);
}

TEST(CliAnnotateExport, WrongCommandLinesAreOneErrorLine) {
    const std::string dir = make_temp_dir("annotate_export_errors");
    const CliResult both = run_ov9d("annotate export " + kAnnotations + " --objects " + kExamples +
                                    " --to " + dir + "/a.json --cutoop " + dir + "/b.json");
    EXPECT_EQ(both.exit_code, 1);
    EXPECT_EQ(both.err,
              "error: annotate export: give exactly one of --to FILE and --cutoop FILE\n");
    const CliResult missing =
        run_ov9d("annotate import --cutoop " + dir + "/none.json --out " + dir);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("error: " + dir + "/none.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace ov9d::test
