// Declared units: the choice between the file's unit and an explicit one, the importers' reading
// of glTF, COLLADA, FBX, AMF and 3MF units, and load_model() putting them together.
#include "ov9d/mesh/mesh_unit.h"

#include <random>

#include <gtest/gtest.h>

#include "mesh_test_util.h"
#include "ov9d/core/error.h"
#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/mesh/xml_root_attribute.h"

namespace ov9d {
namespace {

using test::LogCapture;
using test::mesh_data;
using test::TempDir;

Eigen::Vector3d extents(const std::vector<Eigen::Vector3f>& positions) {
    Eigen::Vector3d min, size;
    bounding_box(positions, &min, &size);
    return size;
}

void expect_extents(const Eigen::Vector3d& size, const Eigen::Vector3d& expected, double tol) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[k], expected[k], tol) << "axis " << k;
}

const MeshUnit kGltf{1000.0, "glTF: metres by specification"};
const MeshUnit kObj{0.0, "OBJ declares none"};

TEST(MeshUnitChoice, DeclaredUnitWithoutAnExplicitOne) {
    const UnitChoice c = choose_unit(kGltf, {});
    EXPECT_EQ(c.mm_per_unit, 1000.0);
    EXPECT_EQ(c.description(), "unit: m (glTF: metres by specification)");
    EXPECT_EQ(c.warning, "");
    EXPECT_EQ(c.declared.mm_per_unit, 1000.0);
}

TEST(MeshUnitChoice, NeitherDeclaredNorGivenIsMillimetres) {
    const UnitChoice c = choose_unit(kObj, {});
    EXPECT_EQ(c.mm_per_unit, 1.0);
    EXPECT_EQ(c.description(), "unit: mm (default; OBJ declares none)");
    EXPECT_EQ(c.warning, "");
    EXPECT_EQ(choose_unit(MeshUnit{}, {}).description(), "unit: mm (default)");
}

TEST(MeshUnitChoice, ExplicitUnitForAUnitlessFile) {
    const UnitChoice m = choose_unit(kObj, {1000.0, "--unit m"});
    EXPECT_EQ(m.mm_per_unit, 1000.0);
    EXPECT_EQ(m.description(), "unit: m (--unit m)");
    EXPECT_EQ(m.warning, "");
    const UnitChoice s = choose_unit(kObj, {15.0, "manifest scale_to_mm"});
    EXPECT_EQ(s.mm_per_unit, 15.0);
    EXPECT_EQ(s.description(), "scale 15 mm/unit (manifest scale_to_mm)");
    EXPECT_EQ(s.warning, "");
}

TEST(MeshUnitChoice, ExplicitUnitThatAgreesDoesNotWarn) {
    const UnitChoice c = choose_unit(kGltf, {1000.0, "--unit m"});
    EXPECT_EQ(c.mm_per_unit, 1000.0);
    EXPECT_EQ(c.description(), "unit: m (glTF: metres by specification; --unit m agrees)");
    EXPECT_EQ(c.warning, "");
    // A float's worth of difference (COLLADA's 0.01 read as a float) is the same unit.
    EXPECT_EQ(choose_unit({10.0 * (1 + 3e-8), "COLLADA"}, {10.0, "manifest unit"}).warning, "");
}

TEST(MeshUnitChoice, ExplicitUnitThatContradictsWinsAndWarns) {
    const UnitChoice c = choose_unit(kGltf, {100.0, "manifest scale_to_mm"});
    EXPECT_EQ(c.mm_per_unit, 100.0);
    EXPECT_EQ(c.description(),
              "scale 100 mm/unit (manifest scale_to_mm; the file declares m: glTF: metres by "
              "specification)");
    EXPECT_EQ(c.warning,
              "manifest scale_to_mm (100 mm/unit) contradicts the unit the file declares, m (glTF: "
              "metres by specification); using 100 mm/unit");
    const UnitChoice mm = choose_unit({10.0, "COLLADA <unit meter=\"0.01\">"}, {1.0, "--unit mm"});
    EXPECT_EQ(mm.mm_per_unit, 1.0);
    EXPECT_EQ(mm.warning,
              "--unit mm (1 mm/unit) contradicts the unit the file declares, cm (COLLADA <unit "
              "meter=\"0.01\">); using 1 mm/unit");
    // Relative 1e-5 is a real difference.
    EXPECT_NE(choose_unit({10.0 * (1 + 1e-5), "x"}, {10.0, "y"}).warning, "");
}

TEST(MeshUnitChoice, NamesAndDigits) {
    EXPECT_EQ(unit_name(1.0), "mm");
    EXPECT_EQ(unit_name(10.0), "cm");
    EXPECT_EQ(unit_name(1000.0), "m");
    EXPECT_EQ(unit_name(25.4), "in");
    EXPECT_EQ(unit_name(304.8), "ft");
    EXPECT_EQ(unit_name(0.001), "µm");
    EXPECT_EQ(unit_name(15.0), "");
    // assimp reads COLLADA's <unit meter> and FBX's UnitScaleFactor as floats.
    EXPECT_EQ(round_to_float_digits(1000.0 * double(0.01f)), 10.0);
    EXPECT_EQ(round_to_float_digits(double(0.0254f)), 0.0254);
    EXPECT_EQ(round_to_float_digits(double(2.54f)), 2.54);
    EXPECT_EQ(format_scale(0.01), "0.01");
    EXPECT_EQ(format_scale(1e-6), "1e-06");
}

// --- Importers' declared units, and load_model --------------------------------------------------

TEST(MeshUnitLoad, GltfIsMetres) {
    // BoxTextured.glb is a unit cube: 1 m, so 1000 mm, per side.
    LogCapture log;
    const Model model = load_model(mesh_data("BoxTextured.glb"));
    EXPECT_EQ(model.mesh.unit.mm_per_unit, 1000.0);
    EXPECT_EQ(model.unit.mm_per_unit, 1000.0);
    EXPECT_EQ(model.unit.description(), "unit: m (glTF: metres by specification)");
    expect_extents(model.info.bbox_size_mm, {1000, 1000, 1000}, 1e-3);
    EXPECT_NEAR(model.info.diameter_mm, 1000 * std::sqrt(3.0), 1e-3);
    EXPECT_TRUE(log.lines.empty()) << log.joined();
}

TEST(MeshUnitLoad, ColladaDuckInCentimetres) {
    // duck.dae: <unit meter="0.01">, vertices spanning 165.4784 × 154.0406 × 115.2534 (read from
    // its float_array; every vertex is used), no node transform on the mesh, Y_UP.
    LogCapture log;  // its texture is not copied
    const Model model = load_model(mesh_data("duck.dae"));
    EXPECT_EQ(model.mesh.unit.mm_per_unit, 10.0);
    EXPECT_EQ(model.mesh.unit.source, "COLLADA <unit meter=\"0.01\">");
    EXPECT_EQ(model.unit.description(), "unit: cm (COLLADA <unit meter=\"0.01\">)");
    expect_extents(model.info.bbox_size_mm, {1654.784, 1540.406, 1152.534}, 0.01);
    // The mesh keeps the file's own numbers: assimp's conversion to metres is undone.
    expect_extents(extents(load_mesh(mesh_data("duck.dae")).positions),
                   {165.4784, 154.0406, 115.2534}, 1e-3);
}

TEST(MeshUnitLoad, FbxSpiderInCentimetres) {
    // spider.fbx: UnitScaleFactor 1 (cm per unit); vertices spanning 150.5915 × 79.7378 ×
    // 193.3824 under model nodes scaled by 100 (read from the binary FBX with a separate script).
    LogCapture log;
    const Model model = load_model(mesh_data("spider.fbx"));
    EXPECT_EQ(model.mesh.unit.mm_per_unit, 10.0);
    EXPECT_EQ(model.unit.description(), "unit: cm (FBX UnitScaleFactor 1 (cm per unit))");
    expect_extents(model.info.bbox_size_mm, {150591.5, 79737.8, 193382.4}, 0.5);
}

TEST(MeshUnitLoad, AmfUnitAttribute) {
    LogCapture log;
    // <amf unit="inch">: a 1 × 1 × 1 pyramid, 25.4 mm.
    const Model inch = load_model(mesh_data("test_with_mat.amf"));
    EXPECT_EQ(inch.unit.description(), "unit: in (AMF unit=\"inch\")");
    expect_extents(inch.info.bbox_size_mm, {25.4, 25.4, 25.4}, 1e-4);
    // No unit attribute: the spec's millimetres.
    const Model plain = load_model(mesh_data("test1.amf"));
    EXPECT_EQ(plain.mesh.unit.mm_per_unit, 1.0);
    EXPECT_EQ(plain.unit.description(),
              "unit: mm (AMF without a unit attribute: millimetres by specification)");
    expect_extents(plain.info.bbox_size_mm, {1.5, 1, 4}, 1e-5);
}

TEST(MeshUnitLoad, ThreeMfUnitIsNotReported) {
    // box.3mf says unit="millimeter", but assimp drops it: ov9d's default applies and says so.
    LogCapture log;
    const Model model = load_model(mesh_data("box.3mf"));
    EXPECT_EQ(model.mesh.unit.mm_per_unit, 0.0);
    EXPECT_EQ(model.unit.description(),
              "unit: mm (default; assimp does not report 3MF's <model unit>)");
    expect_extents(model.info.bbox_size_mm, {10, 20, 30}, 1e-5);
}

TEST(MeshUnitLoad, ExplicitUnitOverridesTheDeclaredOneWithAWarning) {
    LogCapture log;
    const std::string box = mesh_data("BoxTextured.glb");
    const Model model = load_model(box, {1.0, "--unit mm"});
    expect_extents(model.info.bbox_size_mm, {1, 1, 1}, 1e-6);
    EXPECT_EQ(model.unit.mm_per_unit, 1.0);
    ASSERT_EQ(log.lines.size(), 1u) << log.joined();
    EXPECT_EQ(log.lines[0], "warning: " + box +
                                ": --unit mm (1 mm/unit) contradicts the unit the file declares, "
                                "m (glTF: metres by specification); using 1 mm/unit");

    // The explicit unit applies to the file's own numbers, also where assimp had converted them.
    log.lines.clear();
    const std::string duck = mesh_data("duck.dae");
    const Model raw = load_model(duck, {1.0, "manifest unit"});
    expect_extents(raw.info.bbox_size_mm, {165.4784, 154.0406, 115.2534}, 1e-3);
    EXPECT_TRUE(log.contains("warning: " + duck +
                             ": manifest unit (1 mm/unit) contradicts the unit the file declares, "
                             "cm (COLLADA <unit meter=\"0.01\">); using 1 mm/unit"))
        << log.joined();

    // Agreeing is silent.
    log.lines.clear();
    EXPECT_EQ(load_model(box, {1000.0, "--unit m"}).unit.warning, "");
    EXPECT_TRUE(log.lines.empty()) << log.joined();

    EXPECT_THROW(load_model(box, {0.0, "--scale-to-mm"}), Error);
    EXPECT_THROW(load_model(box, {std::nan(""), "--scale-to-mm"}), Error);
}

// OBJ, STL and PLY declare nothing: load_model gives exactly what canonicalize(load_mesh, 1)
// gave before, and an explicit unit exactly canonicalize(load_mesh, unit).
TEST(MeshUnitLoad, UnitlessFormatsAreUnchanged) {
    LogCapture log;
    const struct {
        const char* file;
        const char* source;
    } cases[] = {{"fuze.obj", "OBJ declares none"},
                 {"cylinder.stl", "STL declares none"},
                 {"torus.STL", "STL declares none"},
                 {"bunny.ply", "PLY declares none"}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.file);
        const Model before = canonicalize(load_mesh(mesh_data(c.file)), 1.0);
        const Model after = load_model(mesh_data(c.file));
        EXPECT_EQ(after.mesh.positions, before.mesh.positions);
        EXPECT_EQ(after.mesh.triangles, before.mesh.triangles);
        EXPECT_EQ(after.info.bbox_size_mm, before.info.bbox_size_mm);
        EXPECT_EQ(after.info.diameter_mm, before.info.diameter_mm);
        EXPECT_EQ(after.mesh.unit.mm_per_unit, 0.0);
        EXPECT_EQ(after.unit.description(), std::string("unit: mm (default; ") + c.source + ")");
        const Model metres = load_model(mesh_data(c.file), {1000.0, "--unit m"});
        EXPECT_EQ(metres.mesh.positions,
                  canonicalize(load_mesh(mesh_data(c.file)), 1000.0).mesh.positions);
        EXPECT_EQ(metres.unit.description(), "unit: m (--unit m)");
    }
    EXPECT_TRUE(log.lines.empty()) << log.joined();
}

// A small COLLADA file: Z_UP (assimp turns it to Y_UP), in inches.
std::string collada_box(const std::string& unit_element) {
    return R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>)" +
           unit_element +
           R"(<up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0  1 0 0  0 2 0  0 0 3</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>0 2 1  0 1 3  0 3 2  1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><translate>5 6 7</translate><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

TEST(MeshUnitLoad, ColladaInchesZUp) {
    TempDir dir;
    LogCapture log;
    const Model model = load_model(dir.write("box.dae", collada_box(R"(<unit meter="0.0254"/>)")));
    EXPECT_EQ(model.unit.description(), "unit: in (COLLADA <unit meter=\"0.0254\">)");
    // 1 × 2 × 3 in, z up turned to y up: x stays, y and z swap.
    expect_extents(model.info.bbox_size_mm, {25.4, 76.2, 50.8}, 1e-4);

    const Model metres = load_model(dir.write("m.dae", collada_box("")));
    EXPECT_EQ(metres.unit.description(),
              "unit: m (COLLADA: metres (<unit meter=\"1\"> or no <unit>))");
    expect_extents(metres.info.bbox_size_mm, {1000, 3000, 2000}, 1e-3);
}

TEST(MeshUnitLoad, ColladaWithABadUnitNeverCrashes) {
    TempDir dir;
    LogCapture log;
    for (const char* unit :
         {R"(<unit meter="0"/>)", R"(<unit meter="-0.01"/>)", R"(<unit meter="abc"/>)",
          R"(<unit meter="1e999"/>)", R"(<unit meter="nan"/>)", R"(<unit meter=""/>)"}) {
        SCOPED_TRACE(unit);
        try {
            const Model model = load_model(dir.write("bad.dae", collada_box(unit)));
            EXPECT_TRUE(model.info.bbox_size_mm.allFinite());
            EXPECT_GT(model.unit.mm_per_unit, 0.0);
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), dir.file("bad.dae"));
        }
    }
    // A negative unit is not a unit, but the file's numbers survive: its mirror is undone.
    const Model mirrored = load_model(dir.write("neg.dae", collada_box(R"(<unit meter="-1"/>)")));
    EXPECT_EQ(mirrored.mesh.unit.mm_per_unit, 0.0);
    EXPECT_EQ(mirrored.unit.description(),
              "unit: mm (default; COLLADA <unit meter=\"-1\"> is not a positive scale; ignored)");
    expect_extents(mirrored.info.bbox_size_mm, {1, 3, 2}, 1e-5);
}

// --- The AMF unit reader ----------------------------------------------------------------------

TEST(MeshUnitXml, ReadsTheRootAttribute) {
    auto read = [](const std::string& text) {
        return read_xml_root_attribute(text, "amf", "unit");
    };
    XmlRootAttribute a = read(R"(<amf unit="inch" version="1.1"><object/></amf>)");
    EXPECT_TRUE(a.root_found);
    EXPECT_EQ(a.value, "inch");
    a = read(
        "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- <amf unit=\"meter\"> -->\n"
        "<!DOCTYPE amf [ <!ENTITY x \"<amf unit='feet'>\"> ]>\n"
        "<?pi stuff?>\n<amf version = '1.1'\n  unit = 'micron' unit=\"inch\">");
    EXPECT_TRUE(a.root_found);
    EXPECT_EQ(a.value, "micron");
    a = read("<amf/>");
    EXPECT_TRUE(a.root_found);
    EXPECT_FALSE(a.value);
    a = read("<amf version=\"1\">");
    EXPECT_TRUE(a.root_found);
    EXPECT_FALSE(a.value);
    // Not (or not yet) the root's whole start tag: nothing.
    for (const char* text :
         {"", "<", "<amf", "<amf unit=\"inch\"", "<amf unit=\"inch>", "<amf unit=inch>",
          "<amf unit>", "<amfx unit=\"inch\">", "<model unit=\"inch\">", "text<amf unit=\"inch\">",
          "<!-- open", "<?xml", "<!DOCTYPE amf [ <amf unit=\"inch\">"}) {
        SCOPED_TRACE(text);
        const XmlRootAttribute r = read(text);
        EXPECT_FALSE(r.root_found);
        EXPECT_FALSE(r.value);
    }
}

TEST(MeshUnitXml, AnyBytesAreSafe) {
    // Random bytes, and random cuts and flips of a real start tag: an answer, never a crash or a
    // read past the end (run under the sanitizers to see the latter).
    const std::string real =
        "<?xml version=\"1.0\"?><!DOCTYPE amf [<!ENTITY a 'b'>]><!-- c --><amf unit=\"inch\" "
        "version='1.1'>";
    std::mt19937 rng(7);
    const std::string alphabet = "<>!?-[]'\"= \t\namfunit/\xEF\xBB\xBF";
    for (int round = 0; round < 20000; ++round) {
        std::string text;
        if (round % 2 == 0) {
            const std::size_t n = rng() % 64;
            for (std::size_t i = 0; i < n; ++i)
                text += round % 4 == 0 ? char(rng() & 0xff) : alphabet[rng() % alphabet.size()];
        } else {
            text = real.substr(0, rng() % (real.size() + 1));
            for (int flips = int(rng() % 3); flips > 0 && !text.empty(); --flips)
                text[rng() % text.size()] = alphabet[rng() % alphabet.size()];
        }
        const XmlRootAttribute r = read_xml_root_attribute(text, "amf", "unit");
        if (r.value) {
            EXPECT_TRUE(r.root_found);
            EXPECT_LE(r.value->size(), text.size());
        }
    }
}

TEST(MeshUnitXml, AmfWithAnUnknownUnitIsNotGuessed) {
    // assimp rejects a unit outside its list; one it accepts but ov9d does not know is left
    // undeclared. "millimeters" is assimp's extra spelling.
    TempDir dir;
    LogCapture log;
    const std::string amf = test::read_text(mesh_data("test_with_mat.amf"));
    const std::size_t at = amf.find("unit=\"inch\"");
    ASSERT_NE(at, std::string::npos);
    auto with_unit = [&](const std::string& unit) {
        return std::string(amf).replace(at, 11, "unit=\"" + unit + "\"");
    };
    const Model mm = load_model(dir.write("mm.amf", with_unit("MilliMeters")));
    EXPECT_EQ(mm.unit.description(), "unit: mm (AMF unit=\"MilliMeters\")");
    EXPECT_THROW(load_model(dir.write("bad.amf", with_unit("parsec"))), Error);
}

}  // namespace
}  // namespace ov9d
