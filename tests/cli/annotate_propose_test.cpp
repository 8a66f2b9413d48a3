// `ov9d annotate propose` end to end: one line per object and a summary on stdout, progress and
// warnings on stderr, exit code 1 when a mesh fails (the others still written), help with
// examples, and one `error:` line for a set that is not there.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ov9d/symmetry/annotation_file.h"
#include "run_cli.h"

namespace ov9d::test {
namespace {

namespace fs = std::filesystem;

const std::string kMeshes = std::string(OV9D_TEST_DATA) + "/meshes/";

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

// A 40 × 60 × 90 mm box: three 180° turns, and six quads, so its proposal takes little time.
const char* const kBoxObj =
    "v -20 -30 -45\nv 20 -30 -45\nv -20 30 -45\nv 20 30 -45\n"
    "v -20 -30 45\nv 20 -30 45\nv -20 30 45\nv 20 30 45\n"
    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

// A set in `dir`/set of the box and the teapot (3 mm per unit), and, if `broken`, a mesh of
// garbage bytes between them.
std::string make_set(const std::string& dir, bool broken) {
    write_text(dir + "/set/box_001/box.obj", kBoxObj);
    fs::create_directories(dir + "/set/teapot_001");
    fs::copy_file(kMeshes + "teapot.stl", dir + "/set/teapot_001/teapot.stl");
    std::string objects = R"({"name": "box_001", "mesh": "box_001/box.obj"})";
    if (broken) {
        write_text(dir + "/set/broken_001/broken.stl", "solid x\n\x01\x02\x03 not a mesh");
        objects += R"(, {"name": "broken_001", "mesh": "broken_001/broken.stl"})";
    }
    objects += R"(, {"name": "teapot_001", "mesh": "teapot_001/teapot.stl", "scale_to_mm": 3})";
    write_text(dir + "/set/objectset.json", "{\"objects\": [" + objects + "]}");
    return dir + "/set";
}

TEST(CliAnnotatePropose, OneLinePerObjectAndASummary) {
    const std::string dir = make_temp_dir("propose");
    const std::string set = make_set(dir, false);
    const std::string out = dir + "/annotations";
    const CliResult r = run_ov9d("annotate propose " + quoted(set) + " --out " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 3u) << r.out;
    EXPECT_TRUE(starts_with(lines[0], "box_001 ")) << lines[0];
    EXPECT_TRUE(contains(lines[0], " proposed discrete ")) << lines[0];
    EXPECT_TRUE(contains(lines[0], "3 discrete, 0 continuous")) << lines[0];
    EXPECT_TRUE(starts_with(lines[1], "teapot_001 ")) << lines[1];
    EXPECT_TRUE(contains(lines[1], " proposed none ")) << lines[1];
    EXPECT_TRUE(contains(lines[1], "0 discrete, 0 continuous")) << lines[1];
    EXPECT_EQ(lines[2], "2 proposed, 0 kept (reviewed or unreadable), 0 failed; files in " + out);
    // Progress is on stderr only (stdout is for the lines above), and nothing to warn about.
    EXPECT_TRUE(contains(r.err, "propose: 2/2 objects")) << r.err;
    EXPECT_FALSE(contains(r.out, "objects/s"));
    EXPECT_FALSE(contains(r.err, "warning")) << r.err;

    // The files: status proposed, by this version of ov9d, at a UTC time to the second.
    const SymmetryAnnotation box = read_symmetry_annotation(out + "/box_001.json");
    EXPECT_EQ(box.status, AnnotationStatus::Proposed);
    EXPECT_EQ(box.status_by, std::string("ov9d ") + OV9D_VERSION + " annotate propose");
    EXPECT_TRUE(std::regex_match(box.status_at, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
        << box.status_at;
    EXPECT_EQ(box.symmetry_class(), SymmetryClass::Discrete);
    EXPECT_EQ(read_symmetry_annotation(out + "/teapot_001.json").symmetry_class(),
              SymmetryClass::None);

    // A person accepts the box: the next run keeps it, says so, and proposes the teapot again.
    SymmetryAnnotation accepted = box;
    accepted.status = AnnotationStatus::Accepted;
    accepted.status_by = "ana";
    write_symmetry_annotation(out + "/box_001.json", accepted);
    const CliResult again =
        run_ov9d("annotate propose " + quoted(set) + " --out " + quoted(out) + " --jobs 1");
    ASSERT_EQ(again.exit_code, 0) << again.err;
    const std::vector<std::string> again_lines = lines_of(again.out);
    ASSERT_EQ(again_lines.size(), 3u) << again.out;
    EXPECT_TRUE(
        std::regex_match(again_lines[0], std::regex(R"(box_001 +kept +status accepted by ana)")))
        << again_lines[0];
    EXPECT_TRUE(contains(again_lines[1], " proposed none ")) << again_lines[1];
    EXPECT_EQ(again_lines[2],
              "1 proposed, 1 kept (reviewed or unreadable), 0 failed; files in " + out);
    EXPECT_EQ(read_symmetry_annotation(out + "/box_001.json").status_by, "ana");
    fs::remove_all(dir);
}

TEST(CliAnnotatePropose, ABrokenMeshIsAWarningAndExitCodeOne) {
    const std::string dir = make_temp_dir("propose_broken");
    const std::string set = make_set(dir, true);
    const std::string out = dir + "/annotations";
    const CliResult r = run_ov9d("annotate propose " + quoted(set) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const std::string mesh = set + "/broken_001/broken.stl";
    EXPECT_TRUE(contains(r.err, "warning: " + mesh + ": no symmetry proposal for broken_001: "))
        << r.err;
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 4u) << r.out;
    EXPECT_TRUE(contains(lines[0], " proposed discrete ")) << lines[0];
    EXPECT_TRUE(std::regex_search(lines[1], std::regex("^broken_001 +failed +")) &&
                contains(lines[1], mesh + ": "))
        << lines[1];
    EXPECT_TRUE(contains(lines[2], " proposed none ")) << lines[2];
    EXPECT_EQ(lines[3], "2 proposed, 0 kept (reviewed or unreadable), 1 failed; files in " + out);
    // The others are written; the broken one has no file.
    EXPECT_TRUE(fs::exists(out + "/box_001.json"));
    EXPECT_TRUE(fs::exists(out + "/teapot_001.json"));
    EXPECT_FALSE(fs::exists(out + "/broken_001.json"));
    fs::remove_all(dir);
}

TEST(CliAnnotatePropose, HelpShowsTheExamples) {
    const CliResult r = run_ov9d("annotate propose --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(contains(r.out, "Examples:")) << r.out;
    EXPECT_TRUE(contains(r.out, "ov9d annotate propose examples/objects --out /tmp/annotations"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "--jobs")) << r.out;
    EXPECT_TRUE(contains(r.out, "never overwritten")) << r.out;
    const CliResult annotate = run_ov9d("annotate --help");
    EXPECT_EQ(annotate.exit_code, 0);
    EXPECT_TRUE(contains(annotate.out, "propose")) << annotate.out;
}

TEST(CliAnnotatePropose, AMissingSetIsOneErrorLine) {
    const std::string dir = make_temp_dir("propose_missing");
    const std::string out = dir + "/annotations";
    const CliResult r =
        run_ov9d("annotate propose " + quoted(dir + "/no_such_set") + " --out " + quoted(out));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(starts_with(r.err, "error: " + dir + "/no_such_set: ")) << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));  // nothing made for a run that did not start
    // Without --out, or without a set: refused, naming what is missing.
    const CliResult no_out = run_ov9d("annotate propose " + quoted(dir));
    EXPECT_NE(no_out.exit_code, 0);
    EXPECT_TRUE(contains(no_out.err, "--out")) << no_out.err;
    const CliResult no_set = run_ov9d("annotate propose --out " + quoted(out));
    EXPECT_NE(no_set.exit_code, 0);
    EXPECT_TRUE(contains(no_set.err, "set")) << no_set.err;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ov9d::test
