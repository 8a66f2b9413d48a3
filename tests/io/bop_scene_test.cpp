#include "ov9d/io/bop_scene.h"

#include <gtest/gtest.h>

#include <limits>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::get_file;
using io_test::put_file;
using io_test::TempDir;

// Fixtures in bop_toolkit's exact output format (made with inout.save_json's code in Python).
const char* const kSceneGt = R"json({
  "0": [{"cam_R_m2c": [0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6], "cam_t_m2c": [-12.5, 3.25, 800.0], "obj_id": 1}],
  "1": [{"cam_R_m2c": [0.9895731437977535, -0.11821293089848006, 0.08228423933306886, 0.12142119434532514, 0.9919793413828873, -0.03512662570369992, -0.07747184416280126, 0.04475141604423514, 0.9959896706914436], "cam_t_m2c": [-11.5, 3.25, 800.1], "obj_id": 2}, {"cam_R_m2c": [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0], "cam_t_m2c": [0.0, -0.001, 1234.5678], "obj_id": 10}],
  "2": [{"cam_R_m2c": [0.9711329630170272, -0.1939233856004789, 0.13890460272797686, 0.20280555082600898, 0.9777945869361748, -0.05279824156611953, -0.12558135488968172, 0.07944473724270976, 0.9888972934680874], "cam_t_m2c": [-10.5, 3.25, 800.2], "obj_id": 1}],
  "3": [{"cam_R_m2c": [0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6], "cam_t_m2c": [-9.5, 3.25, 800.3], "obj_id": 2}],
  "4": [{"cam_R_m2c": [0.9075580236131999, -0.33452644398595904, 0.253831621452906, 0.3629701290280513, 0.9288907873947692, -0.0735839012725299, -0.21116609388976754, 0.15891495639880687, 0.9644453936973846], "cam_t_m2c": [-8.5, 3.25, 800.4], "obj_id": 1}],
  "5": [{"cam_R_m2c": [0.863058484769541, -0.39801418838724434, 0.3109899640016493, 0.4401500392273856, 0.894660372899647, -0.07649026167555982, -0.24778618774143743, 0.20289781419598352, 0.9473301864498235], "cam_t_m2c": [-7.5, 3.25, 800.5], "obj_id": 2}, {"cam_R_m2c": [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0], "cam_t_m2c": [0.0, -0.001, 1234.5678], "obj_id": 10}],
  "6": [{"cam_R_m2c": [0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6], "cam_t_m2c": [-6.5, 3.25, 800.6], "obj_id": 1}],
  "7": [{"cam_R_m2c": [0.7508539496685479, -0.5081967030289898, 0.4218464854631439, 0.5848570262078983, 0.8083491920527291, -0.0671851367711188, -0.3068560006947814, 0.29716610630784385, 0.9041745960263645], "cam_t_m2c": [-5.5, 3.25, 800.7], "obj_id": 2}],
  "8": [{"cam_R_m2c": [0.6842700640360548, -0.5537905660046465, 0.4744370226577461, 0.6509382386089373, 0.7571308184892729, -0.05506662519582772, -0.3287155137513098, 0.34650964300870024, 0.8785654092446364], "cam_t_m2c": [-4.5, 3.25, 800.8], "obj_id": 1}],
  "9": [{"cam_R_m2c": [0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6], "cam_t_m2c": [-3.5, 3.25, 800.9], "obj_id": 2}, {"cam_R_m2c": [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0], "cam_t_m2c": [0.0, -0.001, 1234.5678], "obj_id": 10}],
  "10": [{"cam_R_m2c": [0.533458830185175, -0.623710261020918, 0.5713205639522203, 0.7672613901947103, 0.6411221770655193, -0.01650191477524962, -0.3559938701915319, 0.4471553022966265, 0.8205610885327597], "cam_t_m2c": [-2.5, 3.25, 801.0], "obj_id": 1}],
  "11": [{"cam_R_m2c": [0.4507383379638602, -0.6473374785813084, 0.6146455397329188, 0.8163410669001205, 0.5774910292029694, 0.00955895823131353, -0.3611401572547005, 0.4974518067251232, 0.7887455146014847], "cam_t_m2c": [-1.5, 3.25, 801.1], "obj_id": 2}],
  "12": []
})json";

const char* const kSceneCamera = R"json({
  "0": {"cam_K": [1066.778, 0.0, 312.9869, 0.0, 1067.487, 241.3109, 0.0, 0.0, 1.0], "cam_R_w2c": [0.9800665778412416, -0.14048043101898117, 0.14048043101898117, 0.14048043101898117, 0.9900332889206208, 0.009966711079379185, -0.14048043101898117, 0.009966711079379185, 0.9900332889206208], "cam_t_w2c": [0.0, -5.5, 900.25], "depth_scale": 0.1, "elev": 30, "mode": "orbit"},
  "2": {"cam_K": [1066.778, 0.0, 312.9869, 0.0, 1067.487, 241.3109, 0.0, 0.0, 1.0], "depth_scale": 0.1},
  "10": {"cam_K": [1066.778, 0.0, 312.9869, 0.0, 1067.487, 241.3109, 0.0, 0.0, 1.0], "cam_R_w2c": [-0.9982947757947531, 0.04127675266359801, -0.04127675266359801, -0.04127675266359801, 0.0008526121026232181, 0.9991473878973763, 0.04127675266359801, 0.9991473878973763, 0.0008526121026232181], "cam_t_w2c": [100.0, -5.5, 900.25], "depth_scale": 0.1, "elev": 30, "mode": "orbit"}
})json";

const char* const kSceneGtInfo = R"json({
  "0": [{"bbox_obj": [120, 80, 64, 90], "bbox_visib": [122, 80, 60, 88], "px_count_all": 4210, "px_count_valid": 4100, "px_count_visib": 3990, "visib_fract": 0.9477434679334917}],
  "1": [{"bbox_obj": [-1, -1, -1, -1], "bbox_visib": [-1, -1, -1, -1], "px_count_all": 0, "px_count_valid": 0, "px_count_visib": 0, "visib_fract": 0.0}, {"bbox_obj": [600, 400, 80, 120], "bbox_visib": [600, 400, 40, 80], "px_count_all": 7000, "px_count_valid": 2500, "px_count_visib": 2500, "visib_fract": 0.35714285714285715}]
})json";

const char* const kModelsInfo = R"json({
  "1": {"diameter": 172.063, "min_x": -37.9343, "min_y": -38.7996, "min_z": -45.8845, "size_x": 75.8686, "size_y": 77.5992, "size_z": 91.769},
  "2": {"diameter": 101.5, "min_x": -20.0, "min_y": -30.5, "min_z": -45.0, "size_x": 40.0, "size_y": 61.0, "size_z": 90.0, "symmetries_discrete": [[-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], [-0.4999999999999998, -0.8660254037844387, 0, 0, 0.8660254037844387, -0.4999999999999998, 0, 0, 0, 0, 1, 12.5, 0, 0, 0, 1]]},
  "10": {"diameter": 250.0, "min_x": -50.0, "min_y": -50.0, "min_z": -100.0, "size_x": 100.0, "size_y": 100.0, "size_z": 200.0, "symmetries_continuous": [{"axis": [0, 0, 1], "offset": [0, 0, 0]}], "symmetries_discrete": [[1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]]}
})json";

const char* const kCamera = R"json({
  "cx": 312.9869,
  "cy": 241.3109,
  "depth_scale": 0.1,
  "fx": 1066.778,
  "fy": 1067.487,
  "height": 480,
  "width": 640
})json";

// Writes `text`, reads it with `read`, writes it back with `write` and returns the new bytes.
template <typename Read, typename Write>
std::string round_trip(const TempDir& dir, const std::string& text, Read read, Write write) {
    put_file(dir / "in.json", text);
    write(dir / "out.json", read(dir / "in.json"));
    return get_file(dir / "out.json");
}

TEST(BopScene, SceneGtValuesAndByteIdenticalRoundTrip) {
    TempDir dir;
    put_file(dir / "scene_gt.json", kSceneGt);
    const SceneGt gt = read_scene_gt(dir / "scene_gt.json");
    ASSERT_EQ(gt.size(), 13u);
    EXPECT_EQ(gt.rbegin()->first, 12);
    EXPECT_TRUE(gt.at(12).empty());
    const SceneGtInstance& first = gt.at(0).at(0);
    EXPECT_EQ(first.obj_id, 1);
    EXPECT_EQ(first.cam_from_model.R(0, 2), -0.8);  // row-major: third number of the first row
    EXPECT_EQ(first.cam_from_model.R(2, 1), 0.64);
    EXPECT_EQ(first.cam_from_model.t, Vec3(-12.5, 3.25, 800.0));
    ASSERT_EQ(gt.at(9).size(), 2u);
    EXPECT_EQ(gt.at(9)[1].obj_id, 10);
    EXPECT_EQ(gt.at(9)[1].cam_from_model.R(1, 1), -1.0);
    EXPECT_EQ(gt.at(9)[1].cam_from_model.t.z(), 1234.5678);
    EXPECT_EQ(gt.at(1)[0].cam_from_model.R(0, 1), -0.11821293089848006);
    EXPECT_EQ(gt.at(11)[0].cam_from_model.t, Vec3(-1.5, 3.25, 801.1));

    EXPECT_EQ(round_trip(dir, kSceneGt, read_scene_gt, write_scene_gt), kSceneGt);
}

TEST(BopScene, SceneGtKeepsUnknownKeys) {
    TempDir dir;
    const std::string text =
        "{\n  \"3\": [{\"cam_R_m2c\": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], "
        "\"cam_t_m2c\": [0.0, 0.0, 500.0], \"inst_id\": 7, \"note\": \"\\u00e9\", \"obj_id\": "
        "4}]\n}";
    EXPECT_EQ(round_trip(dir, text, read_scene_gt, write_scene_gt), text);
    put_file(dir / "x.json", text);
    EXPECT_EQ(read_scene_gt(dir / "x.json").at(3)[0].extra["inst_id"], 7);
}

TEST(BopScene, WrittenNumbersAreFloatsLikeNumpyTolist) {
    TempDir dir;
    SceneGt gt;
    SceneGtInstance g;
    g.obj_id = 5;
    g.cam_from_model.t = Vec3(0, -25, 1000);
    gt[2].push_back(g);
    gt[10] = {};
    write_scene_gt(dir / "scene_gt.json", gt);
    EXPECT_EQ(get_file(dir / "scene_gt.json"),
              "{\n  \"2\": [{\"cam_R_m2c\": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], "
              "\"cam_t_m2c\": [0.0, -25.0, 1000.0], \"obj_id\": 5}],\n  \"10\": []\n}");
}

TEST(BopScene, SceneCameraValuesExtrasAndRoundTrip) {
    TempDir dir;
    put_file(dir / "scene_camera.json", kSceneCamera);
    const SceneCameras cameras = read_scene_camera(dir / "scene_camera.json");
    ASSERT_EQ(cameras.size(), 3u);
    const SceneCamera& c0 = cameras.at(0);
    EXPECT_EQ(c0.K(0, 0), 1066.778);
    EXPECT_EQ(c0.K(0, 2), 312.9869);
    EXPECT_EQ(c0.K(1, 2), 241.3109);
    EXPECT_EQ(c0.K(1, 0), 0.0);
    EXPECT_EQ(c0.depth_scale, 0.1);
    ASSERT_TRUE(c0.cam_from_world.has_value());
    EXPECT_EQ(c0.cam_from_world->R(0, 1), -0.14048043101898117);
    EXPECT_EQ(c0.cam_from_world->t, Vec3(0.0, -5.5, 900.25));
    EXPECT_EQ(c0.extra, Json::parse(R"({"elev": 30, "mode": "orbit"})"));
    EXPECT_TRUE(c0.extra["elev"].is_number_integer());
    EXPECT_FALSE(cameras.at(2).cam_from_world.has_value());
    EXPECT_TRUE(cameras.at(2).extra.empty());
    EXPECT_EQ(cameras.at(10).cam_from_world->t.x(), 100.0);

    EXPECT_EQ(round_trip(dir, kSceneCamera, read_scene_camera, write_scene_camera), kSceneCamera);
}

TEST(BopScene, SceneGtInfoValuesAndRoundTrip) {
    TempDir dir;
    put_file(dir / "scene_gt_info.json", kSceneGtInfo);
    const SceneGtInfos info = read_scene_gt_info(dir / "scene_gt_info.json");
    const SceneGtInfo& a = info.at(0).at(0);
    EXPECT_EQ(a.bbox_obj, (std::array<int, 4>{120, 80, 64, 90}));
    EXPECT_EQ(a.bbox_visib, (std::array<int, 4>{122, 80, 60, 88}));
    EXPECT_EQ(a.px_count_all, 4210);
    EXPECT_EQ(a.px_count_valid, 4100);
    EXPECT_EQ(a.px_count_visib, 3990);
    EXPECT_EQ(a.visib_fract, 3990.0 / 4210.0);
    EXPECT_EQ(info.at(1).at(0).bbox_obj, (std::array<int, 4>{-1, -1, -1, -1}));
    EXPECT_EQ(info.at(1).at(1).visib_fract, 2500.0 / 7000.0);

    EXPECT_EQ(round_trip(dir, kSceneGtInfo, read_scene_gt_info, write_scene_gt_info), kSceneGtInfo);
}

TEST(BopScene, ModelsInfoSymmetriesAndRoundTrip) {
    TempDir dir;
    put_file(dir / "models_info.json", kModelsInfo);
    const ModelsInfo models = read_models_info(dir / "models_info.json");
    ASSERT_EQ(models.size(), 3u);
    const ObjectInfo& o1 = models.at(1);
    EXPECT_EQ(o1.obj_id, 1);
    EXPECT_EQ(o1.diameter_mm, 172.063);
    EXPECT_EQ(o1.bbox_min_mm, Vec3(-37.9343, -38.7996, -45.8845));
    EXPECT_EQ(o1.bbox_size_mm, Vec3(75.8686, 77.5992, 91.769));
    EXPECT_EQ(o1.symmetry_class(), SymmetryClass::None);

    const ObjectInfo& o2 = models.at(2);
    ASSERT_EQ(o2.symmetries_discrete.size(), 2u);
    EXPECT_EQ(o2.symmetries_discrete[0].R, Vec3(-1, -1, 1).asDiagonal().toDenseMatrix());
    EXPECT_EQ(o2.symmetries_discrete[1].R(0, 1), -0.8660254037844387);  // row-major 4×4
    EXPECT_EQ(o2.symmetries_discrete[1].R(1, 0), 0.8660254037844387);
    EXPECT_EQ(o2.symmetries_discrete[1].t, Vec3(0, 0, 12.5));  // 4th column, mm
    EXPECT_EQ(o2.symmetry_class(), SymmetryClass::Discrete);

    const ObjectInfo& o10 = models.at(10);
    EXPECT_EQ(o10.obj_id, 10);
    ASSERT_EQ(o10.symmetries_continuous.size(), 1u);
    EXPECT_EQ(o10.symmetries_continuous[0].axis, Vec3(0, 0, 1));
    EXPECT_EQ(o10.symmetries_continuous[0].offset, Vec3(0, 0, 0));
    EXPECT_EQ(o10.symmetry_class(), SymmetryClass::Continuous);

    EXPECT_EQ(round_trip(dir, kModelsInfo, read_models_info, write_models_info), kModelsInfo);
}

TEST(BopScene, ModelsInfoWritesWholeSymmetryNumbersAsIntegers) {
    ObjectInfo info;
    info.diameter_mm = 10;
    info.bbox_size_mm = Vec3(1, 2, 3);
    info.symmetries_continuous.push_back({Vec3(0, 1, 0), Vec3(0.5, 0, -2)});
    EXPECT_EQ(dump_python_json(models_info_entry_to_json(info)),
              R"({"diameter": 10.0, "min_x": 0.0, "min_y": 0.0, "min_z": 0.0, "size_x": 1.0, )"
              R"("size_y": 2.0, "size_z": 3.0, "symmetries_continuous": [{"axis": [0, 1, 0], )"
              R"("offset": [0.5, 0, -2]}]})");
}

TEST(BopScene, CameraJsonValuesAndRoundTrip) {
    TempDir dir;
    put_file(dir / "camera.json", kCamera);
    const CameraJson c = read_camera_json(dir / "camera.json");
    EXPECT_EQ(c.fx, 1066.778);
    EXPECT_EQ(c.fy, 1067.487);
    EXPECT_EQ(c.cx, 312.9869);
    EXPECT_EQ(c.cy, 241.3109);
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 480);
    EXPECT_EQ(c.depth_scale, 0.1);
    EXPECT_EQ(round_trip(dir, kCamera, read_camera_json, write_camera_json), kCamera);
}

// The reason of the Error that `parse` throws for `text`, checking it names `source`.
template <typename Parse>
std::string failure(Parse parse, const std::string& text) {
    try {
        parse(Json::parse(text), "f.json");
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "f.json");
        return e.reason();
    }
    ADD_FAILURE() << "accepted: " << text;
    return "";
}

const char* const kR = "[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]";

std::string gt_entry(const std::string& R, const std::string& t, const std::string& obj_id) {
    return "{\"cam_R_m2c\": " + R + ", \"cam_t_m2c\": " + t + ", \"obj_id\": " + obj_id + "}";
}

TEST(BopScene, SceneGtErrorsNameImageInstanceAndField) {
    const std::string ok = gt_entry(kR, "[0, 0, 1]", "1");
    const std::string short_R = gt_entry("[1, 0, 0, 0, 1, 0, 0, 0]", "[0, 0, 1]", "1");
    EXPECT_EQ(
        failure(parse_scene_gt, "{\"12\": [" + ok + ", " + ok + ", " + ok + ", " + short_R + "]}"),
        "im 12, gt 3: cam_R_m2c has 8 numbers, expected 9");
    EXPECT_EQ(failure(parse_scene_gt, "{\"0\": [" + gt_entry(kR, "[0, 0, 1]", "-1") + "]}"),
              "im 0, gt 0: obj_id is -1, expected a non-negative integer");
    EXPECT_EQ(failure(parse_scene_gt, "{\"0\": [" + gt_entry(kR, "[0, 0, 1]", "\"1\"") + "]}"),
              "im 0, gt 0: obj_id is a string, expected an integer");
    EXPECT_EQ(failure(parse_scene_gt, "{\"0\": [" + gt_entry(kR, "[0, 0, 1]", "1.5") + "]}"),
              "im 0, gt 0: obj_id is 1.5, expected an integer");
    EXPECT_EQ(failure(parse_scene_gt, "{\"0\": [" + gt_entry(kR, "[0, null, 1]", "1") + "]}"),
              "im 0, gt 0: cam_t_m2c[1] is null, expected a number");
    EXPECT_EQ(failure(parse_scene_gt, "{\"0\": [" + gt_entry(kR, "{}", "1") + "]}"),
              "im 0, gt 0: cam_t_m2c is an object, expected an array of 3 numbers");
    EXPECT_EQ(
        failure(parse_scene_gt,
                "{\"0\": [" + gt_entry("[2, 0, 0, 0, 1, 0, 0, 0, 1]", "[0, 0, 1]", "1") + "]}"),
        "im 0, gt 0: cam_R_m2c is not a rotation matrix");
    EXPECT_EQ(failure(parse_scene_gt, R"({"0": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1]}]})"),
              "im 0, gt 0: missing obj_id");
    EXPECT_EQ(failure(parse_scene_gt, "{\"abc\": []}"),
              "key \"abc\" is not a valid image id (expected a non-negative integer)");
    EXPECT_EQ(failure(parse_scene_gt, "{\"-1\": []}"),
              "key \"-1\" is not a valid image id (expected a non-negative integer)");
    EXPECT_EQ(failure(parse_scene_gt, "{\"99999999999\": []}"),
              "key \"99999999999\" is not a valid image id (expected a non-negative integer)");
    EXPECT_EQ(failure(parse_scene_gt, "{\"7\": [], \"007\": []}"),
              "image id 7 appears twice (keys \"007\" and \"7\")");
    EXPECT_EQ(failure(parse_scene_gt, "{\"3\": {}}"),
              "im 3 is an object, expected an array of instances");
    EXPECT_EQ(failure(parse_scene_gt, "{\"3\": [[]]}"),
              "im 3, gt 0: is an array, expected an object");
    EXPECT_EQ(failure(parse_scene_gt, "[]"), "is an array, expected an object keyed by image ids");

    // Non-finite values cannot come from a file (read_json refuses them) but can from code.
    Json j = Json::parse("{\"0\": [" + ok + "]}");
    j["0"][0]["cam_t_m2c"][2] = std::numeric_limits<double>::infinity();
    try {
        parse_scene_gt(j, "code");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.reason(), "im 0, gt 0: cam_t_m2c[2] is inf, expected a finite number");
    }
}

TEST(BopScene, SceneCameraAndGtInfoErrors) {
    const std::string K = "[1, 0, 2, 0, 1, 2, 0, 0, 1]";
    EXPECT_EQ(failure(parse_scene_camera, "{\"4\": {\"cam_K\": " + K + ", \"depth_scale\": 0}}"),
              "im 4: depth_scale is 0.0, expected > 0");
    EXPECT_EQ(failure(parse_scene_camera, "{\"4\": {\"cam_K\": " + K + "}}"),
              "im 4: missing depth_scale");
    EXPECT_EQ(failure(parse_scene_camera, "{\"4\": {\"cam_K\": " + K +
                                              ", \"depth_scale\": 1, \"cam_R_w2c\": " + kR + "}}"),
              "im 4: cam_R_w2c without cam_t_w2c");
    EXPECT_EQ(failure(parse_scene_camera, "{\"4\": {\"cam_K\": [1, 2], \"depth_scale\": 1}}"),
              "im 4: cam_K has 2 numbers, expected 9");

    const std::string info =
        R"({"bbox_obj": [1, 2, 3, 4], "bbox_visib": [1, 2, 3, 4.5], "px_count_all": 1, )"
        R"("px_count_valid": 1, "px_count_visib": 1, "visib_fract": 1.0})";
    EXPECT_EQ(failure(parse_scene_gt_info, "{\"0\": [" + info + "]}"),
              "im 0, gt 0: bbox_visib[3] is 4.5, expected an integer");
    const std::string info2 =
        R"({"bbox_obj": [1, 2, 3, 4], "bbox_visib": [1, 2, 3, 4], "px_count_all": 1, )"
        R"("px_count_valid": 1, "px_count_visib": -3, "visib_fract": 1.5})";
    EXPECT_EQ(failure(parse_scene_gt_info, "{\"0\": [" + info2 + "]}"),
              "im 0, gt 0: px_count_visib is -3, expected a non-negative integer");
}

TEST(BopScene, ModelsInfoAndCameraErrors) {
    const std::string box =
        R"("diameter": 1, "min_x": 0, "min_y": 0, "min_z": 0, "size_x": 1, "size_y": 1, "size_z": 1)";
    EXPECT_EQ(failure(parse_models_info,
                      "{\"3\": {" + box +
                          R"(, "symmetries_discrete": [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]]}})"),
              "obj 3: symmetries_discrete[0] has 12 numbers, expected 16");
    EXPECT_EQ(
        failure(
            parse_models_info,
            "{\"3\": {" + box +
                R"(, "symmetries_discrete": [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1]]}})"),
        "obj 3: symmetries_discrete[0] has the last row [0.0, 0.0, 0.5, 1.0], expected [0, 0, 0, 1]");
    EXPECT_EQ(
        failure(parse_models_info,
                "{\"3\": {" + box +
                    R"(, "symmetries_continuous": [{"axis": [0, 0, 0], "offset": [0, 0, 0]}]}})"),
        "obj 3: symmetries_continuous[0].axis is zero");
    EXPECT_EQ(failure(parse_models_info,
                      "{\"3\": {" + box + R"(, "symmetries_continuous": [{"axis": [0, 0, 1]}]}})"),
              "obj 3: missing symmetries_continuous[0].offset");
    EXPECT_EQ(failure(parse_models_info, R"({"3": {"diameter": -1}})"),
              "obj 3: diameter is -1.0, expected >= 0");
    EXPECT_EQ(failure(parse_models_info, R"({"x1": {}})"),
              "key \"x1\" is not a valid object id (expected a non-negative integer)");

    const std::string cam =
        R"("cx": 1, "cy": 1, "depth_scale": 1, "fx": 1, "fy": 1, "height": 480)";
    EXPECT_EQ(failure(parse_camera_json, "{" + cam + ", \"width\": 640.0}"),
              "width is 640.0, expected an integer");
    EXPECT_EQ(failure(parse_camera_json, "{" + cam + ", \"width\": 0}"),
              "image size is 0×480, expected positive width and height");
    EXPECT_EQ(failure(parse_camera_json, "{" + cam + "}"), "missing width");
}

TEST(BopScene, ReadErrorsNameTheFile) {
    TempDir dir;
    put_file(dir / "scene_gt.json", "{\"0\": [{\"obj_id\": 1e400}]}");
    try {
        read_scene_gt(dir / "scene_gt.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "scene_gt.json");
        EXPECT_EQ(e.reason(),
                  "invalid JSON at line 1, column 19: the number 1e400 is too large for a double");
    }
    put_file(dir / "scene_camera.json", "{\"0\": {\"cam_K\": [1, 2]}}");
    try {
        read_scene_camera(dir / "scene_camera.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  dir / "scene_camera.json" + ": im 0: cam_K has 2 numbers, expected 9");
    }
}

}  // namespace
}  // namespace ov9d
