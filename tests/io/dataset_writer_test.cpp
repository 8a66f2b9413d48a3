// The resumable dataset writer: a frame's images land whole and decode to what was written, its
// record marks it done, the scene files are assembled from the records in im_id order and come
// out byte-identical when assembled again, and bad input or a failed write leaves no record.
#include "ov9d/io/dataset_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

namespace fs = std::filesystem;
using io_test::folder_entries;
using io_test::get_file;
using io_test::put_file;
using io_test::TempDir;

constexpr int kW = 4, kH = 3;
const std::string kSplit = "train", kScene = "000001";

// Tiny images whose pixels all differ, so a swapped or shifted pixel shows.
struct FrameImages {
    Rgb8Image rgb{kW, kH, 3, {}};
    DepthImage depth{kW, kH, 1, {}};
    NocsMap nocs;
    MaskImage mask0{kW, kH, 1, {}}, mask1{kW, kH, 1, {}}, visib0{kW, kH, 1, {}},
        visib1{kW, kH, 1, {}};

    explicit FrameImages(int seed) {
        for (int i = 0; i < kW * kH * 3; ++i) rgb.pixels.push_back(std::uint8_t(seed + 7 * i));
        for (int i = 0; i < kW * kH; ++i) {
            depth.pixels.push_back(std::uint16_t(seed * 1000 + 4099 * i));
            mask0.pixels.push_back(i % 2 ? 255 : 0);
            visib0.pixels.push_back(i % 4 == 1 ? 255 : 0);
            mask1.pixels.push_back(i < 5 ? 255 : 0);
            visib1.pixels.push_back(i < 3 ? 255 : 0);
        }
        nocs.width = kW;
        nocs.height = kH;
        for (int i = 0; i < kW * kH; ++i) {
            nocs.nocs.emplace_back(0.05f * i, 0.5f, 1.0f - 0.05f * i + 0.001f * seed);
            nocs.visible.push_back(i == 0 ? 0 : 1);
        }
    }

    FrameImageFiles files() const {
        FrameImageFiles f;
        f.rgb = &rgb;
        f.depth = &depth;
        f.nocs = &nocs;
        f.masks = {&mask0, &mask1};
        f.masks_visib = {&visib0, &visib1};
        return f;
    }
};

SceneGtInstance gt_instance(int obj_id, double angle, double tz) {
    SceneGtInstance g;
    g.obj_id = obj_id;
    g.cam_from_model.R = Eigen::AngleAxisd(angle, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    g.cam_from_model.t = Vec3(12.5, -3.25, tz);
    return g;
}

FrameRecord frame_record(int im_id) {
    FrameRecord r;
    r.camera.K << 500, 0, 2, 0, 510, 1.5, 0, 0, 1;
    r.camera.depth_scale = 0.1;
    if (im_id % 2)
        r.camera.cam_from_world = RigidTransform{
            Eigen::AngleAxisd(0.1 * im_id, Vec3::UnitY()).toRotationMatrix(), Vec3(0, 0, 800)};
    r.gt = {gt_instance(1, 0.1 * im_id, 700 + im_id), gt_instance(2, 0.3, 900.125)};
    SceneGtInfo info;
    info.bbox_obj = {0, 0, 4, 3};
    info.bbox_visib = {1, 0, 2, 3};
    info.px_count_all = 12;
    info.px_count_valid = 11;
    info.px_count_visib = 3 + im_id;
    info.visib_fract = 0.25;
    r.gt_info = {info, info};
    r.meta = Json::array({{{"size_x", 10.5}, {"im", im_id}}, {{"size_x", 20}}});
    return r;
}

CameraJson ycbv_camera_json() {
    CameraJson camera;
    camera.fx = 1066.778;
    camera.fy = 1067.487;
    camera.cx = 312.9869;
    camera.cy = 241.3109;
    camera.width = 640;
    camera.height = 480;
    camera.depth_scale = 0.1;
    return camera;
}

DatasetLayout layout_at(const std::string& root, const std::string& ext = ".png") {
    DatasetLayout layout;
    layout.root = root;
    layout.rgb_ext = ext;
    return layout;
}

// Every entry below `dir` whose name starts with a dot: where temporaries would hide.
std::vector<std::string> hidden_entries(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name[0] == '.' && name != ".ov9d") out.push_back(e.path().string());
    }
    return out;
}

TEST(DatasetWriter, LayoutPaths) {
    const DatasetLayout l = layout_at("/d");
    EXPECT_EQ(l.scene_dir("train", "000003"), "/d/train/000003");
    EXPECT_EQ(l.image_path("train", "000003", "rgb", 12, ".jpg"), "/d/train/000003/rgb/000012.jpg");
    EXPECT_EQ(l.mask_path("train", "000003", "mask_visib", 12, 1),
              "/d/train/000003/mask_visib/000012_000001.png");
    EXPECT_EQ(l.model_path(7), "/d/models/obj_000007.ply");
    EXPECT_EQ(l.state_dir(), "/d/.ov9d");
    EXPECT_EQ(l.frame_record_path("train", "000003", 12),
              "/d/.ov9d/frames/train/000003/000012.json");
    EXPECT_EQ(l.object_record_path(7), "/d/.ov9d/objects/000007.json");
}

TEST(DatasetWriter, FrameImagesDecodeToWhatWasWritten) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(3);
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 5));
    write_frame(layout, kSplit, kScene, 5, images.files(), frame_record(5));
    EXPECT_TRUE(frame_done(layout, kSplit, kScene, 5));
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 6));
    EXPECT_TRUE(fs::is_regular_file(layout.frame_record_path(kSplit, kScene, 5)));

    const std::string scene = layout.scene_dir(kSplit, kScene);
    EXPECT_EQ(folder_entries(scene),
              (std::vector<std::string>{"depth", "mask", "mask_visib", "nocs", "rgb"}));
    EXPECT_EQ(folder_entries(scene + "/rgb"), std::vector<std::string>{"000005.png"});
    EXPECT_EQ(folder_entries(scene + "/mask"),
              (std::vector<std::string>{"000005_000000.png", "000005_000001.png"}));
    EXPECT_EQ(folder_entries(scene + "/mask_visib"),
              (std::vector<std::string>{"000005_000000.png", "000005_000001.png"}));
    EXPECT_TRUE(hidden_entries(dir.path()).empty());

    const Rgb8Image rgb = read_rgb_image(layout.image_path(kSplit, kScene, "rgb", 5, ".png"));
    EXPECT_EQ(rgb.width, kW);
    EXPECT_EQ(rgb.height, kH);
    EXPECT_EQ(rgb.pixels, images.rgb.pixels);
    const DepthImage depth = read_depth_png(layout.image_path(kSplit, kScene, "depth", 5, ".png"));
    EXPECT_EQ(depth.pixels, images.depth.pixels);
    const NocsPngImage nocs = read_nocs_png(layout.image_path(kSplit, kScene, "nocs", 5, ".png"));
    EXPECT_EQ(nocs.pixels, nocs_to_png_values(images.nocs).pixels);
    EXPECT_EQ(nocs.at(0, 0, 0), 0);  // not visible
    EXPECT_EQ(read_mask_png(layout.mask_path(kSplit, kScene, "mask", 5, 0)).pixels,
              images.mask0.pixels);
    EXPECT_EQ(read_mask_png(layout.mask_path(kSplit, kScene, "mask", 5, 1)).pixels,
              images.mask1.pixels);
    EXPECT_EQ(read_mask_png(layout.mask_path(kSplit, kScene, "mask_visib", 5, 0)).pixels,
              images.visib0.pixels);
    EXPECT_EQ(read_mask_png(layout.mask_path(kSplit, kScene, "mask_visib", 5, 1)).pixels,
              images.visib1.pixels);

    // JPEG when the layout says so.
    const DatasetLayout jpeg = layout_at(dir.path(), ".jpg");
    write_frame(jpeg, kSplit, kScene, 6, images.files(), frame_record(6));
    EXPECT_EQ(folder_entries(scene + "/rgb"),
              (std::vector<std::string>{"000005.png", "000006.jpg"}));
    const std::string bytes = get_file(jpeg.image_path(kSplit, kScene, "rgb", 6, ".jpg"));
    ASSERT_GE(bytes.size(), 2u);
    EXPECT_EQ(std::uint8_t(bytes[0]), 0xFF);
    EXPECT_EQ(std::uint8_t(bytes[1]), 0xD8);
}

TEST(DatasetWriter, SceneFilesInNumericImIdOrder) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    for (int im_id : {10, 2, 1})
        write_frame(layout, kSplit, kScene, im_id, images.files(), frame_record(im_id));
    EXPECT_EQ(write_scene_files(layout, kSplit, kScene), 3);

    const std::string scene = layout.scene_dir(kSplit, kScene);
    const std::string text = get_file(scene + "/scene_gt.json");
    const size_t k1 = text.find("\"1\":"), k2 = text.find("\"2\":"), k10 = text.find("\"10\":");
    ASSERT_NE(k1, std::string::npos);
    ASSERT_NE(k2, std::string::npos);
    ASSERT_NE(k10, std::string::npos);
    EXPECT_LT(k1, k2);
    EXPECT_LT(k2, k10);

    // The same bytes as the typed writers give for the same maps.
    SceneCameras cameras;
    SceneGt gt;
    SceneGtInfos gt_info;
    Json meta = Json::object();
    for (int im_id : {1, 2, 10}) {
        const FrameRecord r = frame_record(im_id);
        cameras[im_id] = r.camera;
        gt[im_id] = r.gt;
        gt_info[im_id] = r.gt_info;
        meta[std::to_string(im_id)] = r.meta;
    }
    TempDir ref;
    write_scene_gt(ref / "scene_gt.json", gt);
    write_scene_camera(ref / "scene_camera.json", cameras);
    write_scene_gt_info(ref / "scene_gt_info.json", gt_info);
    write_bop_json(ref / "scene_meta.json", meta);
    for (const char* name :
         {"scene_gt.json", "scene_camera.json", "scene_gt_info.json", "scene_meta.json"}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(get_file(scene + "/" + name), get_file(ref / name));
    }
    EXPECT_EQ(text, get_file(ref / "scene_gt.json"));

    // Read back, the poses are the ones written.
    const SceneGt back = read_scene_gt(scene + "/scene_gt.json");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back.at(10).at(0).cam_from_model.R, gt.at(10).at(0).cam_from_model.R);
    EXPECT_EQ(back.at(10).at(0).cam_from_model.t, gt.at(10).at(0).cam_from_model.t);
}

TEST(DatasetWriter, ReassembledSceneFilesAreByteIdentical) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(2);
    for (int im_id : {0, 1, 2})
        write_frame(layout, kSplit, kScene, im_id, images.files(), frame_record(im_id));
    ASSERT_EQ(write_scene_files(layout, kSplit, kScene), 3);
    const std::string scene = layout.scene_dir(kSplit, kScene);
    const char* const names[] = {"scene_gt.json", "scene_camera.json", "scene_gt_info.json",
                                 "scene_meta.json"};
    std::vector<std::string> first;
    for (const char* name : names) first.push_back(get_file(scene + "/" + name));

    // A resumed run: frame 1 rendered again, the records assembled again.
    write_frame(layout, kSplit, kScene, 1, images.files(), frame_record(1));
    ASSERT_EQ(write_scene_files(layout, kSplit, kScene), 3);
    for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(get_file(scene + "/" + names[i]), first[i]);

    // A temporary and a stray file among the records are not records.
    const fs::path records = fs::path(layout.frame_record_path(kSplit, kScene, 0)).parent_path();
    put_file((records / ".000003.json.tmp.1.2").string(), "{");
    put_file((records / "notes.txt").string(), "x");
    put_file((records / "00004.json").string(), "{");
    ASSERT_EQ(write_scene_files(layout, kSplit, kScene), 3);
    for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(get_file(scene + "/" + names[i]), first[i]);
}

TEST(DatasetWriter, NoRecordsNoSceneFiles) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    EXPECT_EQ(write_scene_files(layout, kSplit, kScene), 0);
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(DatasetWriter, MismatchedImagesThrowBeforeWriting) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    FrameImageFiles one_mask = images.files();
    one_mask.masks.pop_back();
    one_mask.masks_visib.pop_back();  // 1 mask, 2 gt instances
    EXPECT_THROW(write_frame(layout, kSplit, kScene, 0, one_mask, frame_record(0)), Error);
    FrameImageFiles uneven = images.files();
    uneven.masks_visib.pop_back();  // 2 amodal masks, 1 visible
    EXPECT_THROW(write_frame(layout, kSplit, kScene, 0, uneven, frame_record(0)), Error);
    FrameImageFiles no_rgb = images.files();
    no_rgb.rgb = nullptr;
    EXPECT_THROW(write_frame(layout, kSplit, kScene, 0, no_rgb, frame_record(0)), Error);
    FrameRecord short_info = frame_record(0);
    short_info.gt_info.pop_back();
    try {
        write_frame(layout, kSplit, kScene, 0, images.files(), short_info);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), layout.scene_dir(kSplit, kScene));
    }
    EXPECT_TRUE(folder_entries(dir.path()).empty());
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 0));
}

TEST(DatasetWriter, CorruptRecordIsNamed) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    write_frame(layout, kSplit, kScene, 0, images.files(), frame_record(0));
    const std::string bad = layout.frame_record_path(kSplit, kScene, 3);
    for (const char* text : {"{\"scene_camera\": ", "[]", "{\"scene_camera\": {}}"}) {
        SCOPED_TRACE(text);
        put_file(bad, text);
        try {
            write_scene_files(layout, kSplit, kScene);
            ADD_FAILURE();
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), bad);
        }
    }
    // A record whose pose is no rotation: named too.
    Json record = parse_json(get_file(layout.frame_record_path(kSplit, kScene, 0)), "record");
    record["scene_gt"][0]["cam_R_m2c"] = Json::array({2, 0, 0, 0, 1, 0, 0, 0, 1});
    put_file(bad, record.dump());
    try {
        write_scene_files(layout, kSplit, kScene);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), bad);
    }
    // Nothing assembled from a broken set of records.
    EXPECT_FALSE(fs::exists(layout.scene_dir(kSplit, kScene) + "/scene_gt.json"));
}

TEST(DatasetWriter, RootFilesFromObjectRecords) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    ObjectInfo can;
    can.obj_id = 2;
    can.bbox_min_mm = Vec3(-30, -30, -50);
    can.bbox_size_mm = Vec3(60, 60, 100);
    can.diameter_mm = 123.5;
    can.symmetries_continuous = {ContinuousSymmetry{Vec3::UnitZ(), Vec3::Zero()}};
    can.symmetries_discrete = {RigidTransform{Vec3(1, -1, -1).asDiagonal(), Vec3::Zero()}};
    ObjectInfo duck;
    duck.obj_id = 1;
    duck.bbox_min_mm = Vec3(-10, -20, -30);
    duck.bbox_size_mm = Vec3(20, 40, 60);
    duck.diameter_mm = 75.25;
    const Json can_entry = {{"name", "can_001"}, {"category", "can"}, {"symmetry", "continuous"}};
    const Json duck_entry = {{"name", "duck_001"}, {"category", "toy"}, {"symmetry", "none"}};
    write_object_record(layout, can, can_entry);
    write_object_record(layout, duck, duck_entry);
    EXPECT_EQ(read_object_record(layout, 2), can_entry);
    EXPECT_EQ(read_object_record(layout, 1), duck_entry);
    EXPECT_TRUE(read_object_record(layout, 3).is_null());

    const CameraJson camera = ycbv_camera_json();
    write_dataset_root_files(layout, camera, {"can", "toy"});

    const Json objects = read_json(dir / "objects.json");
    EXPECT_EQ(objects, (Json{{"1", duck_entry}, {"2", can_entry}}));
    const std::string objects_text = get_file(dir / "objects.json");
    EXPECT_LT(objects_text.find("\"1\":"), objects_text.find("\"2\":"));
    EXPECT_EQ(read_json(dir / "class_list.json"), Json::array({"can", "toy"}));
    const CameraJson camera_back = read_camera_json(dir / "camera.json");
    EXPECT_EQ(camera_back.fx, camera.fx);
    EXPECT_EQ(camera_back.width, 640);
    EXPECT_EQ(camera_back.depth_scale, 0.1);

    const std::string models_info = get_file(dir / "models/models_info.json");
    EXPECT_FALSE(models_info.empty());
    EXPECT_EQ(get_file(dir / "models_info_with_symmetry.json"), models_info);
    const ModelsInfo info = read_models_info(dir / "models/models_info.json");
    ASSERT_EQ(info.size(), 2u);
    EXPECT_EQ(info.at(1).diameter_mm, 75.25);
    EXPECT_EQ(info.at(1).bbox_size_mm, duck.bbox_size_mm);
    EXPECT_TRUE(info.at(1).symmetries_discrete.empty());
    EXPECT_EQ(info.at(2).bbox_min_mm, can.bbox_min_mm);
    ASSERT_EQ(info.at(2).symmetries_continuous.size(), 1u);
    EXPECT_EQ(info.at(2).symmetries_continuous[0].axis, Vec3::UnitZ());
    ASSERT_EQ(info.at(2).symmetries_discrete.size(), 1u);
    EXPECT_EQ(info.at(2).symmetries_discrete[0].R, can.symmetries_discrete[0].R);

    // Written again from the same records: the same bytes.
    write_dataset_root_files(layout, camera, {"can", "toy"});
    EXPECT_EQ(get_file(dir / "models/models_info.json"), models_info);
    EXPECT_EQ(get_file(dir / "objects.json"), objects_text);
    EXPECT_TRUE(hidden_entries(dir.path()).empty());
}

TEST(DatasetWriter, CorruptObjectRecordIsNamed) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const std::string bad = layout.object_record_path(4);
    for (const char* text : {"{", "{\"objects\": {}}", "{\"models_info\": {}, \"objects\": {}}"}) {
        SCOPED_TRACE(text);
        put_file(bad, text);
        try {
            write_dataset_root_files(layout, ycbv_camera_json(), {});
            ADD_FAILURE();
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), bad);
        }
    }
    put_file(bad, "[1]");
    try {
        read_object_record(layout, 4);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), bad);
    }
}

TEST(DatasetWriter, RemoveStaleTemporaries) {
    TempDir dir;
    const std::vector<std::string> stale = {
        "train/000001/rgb/.000000.png.tmp.123.4.png",
        "train/000001/mask/.000000_000001.png.tmp.99.140234.png",
        ".ov9d/frames/train/000001/.000002.json.tmp.5.6",
        ".camera.json.tmp.7.8",
    };
    const std::vector<std::string> kept = {
        "train/000001/rgb/000000.png",
        "train/000001/rgb/.gitkeep",
        ".hidden",
        "train/000001/a.tmp.b.png",
        ".ov9d/frames/train/000001/000001.json",
        "notes.tmp.txt",
    };
    for (const std::string& p : stale) put_file(dir / p, "x");
    for (const std::string& p : kept) put_file(dir / p, "x");
    fs::create_directories(dir / "train/.dir.tmp.1.2");  // a folder is never removed
    EXPECT_EQ(remove_stale_temporaries(dir.path()), int(stale.size()));
    for (const std::string& p : stale) EXPECT_FALSE(fs::exists(dir / p)) << p;
    for (const std::string& p : kept) EXPECT_TRUE(fs::exists(dir / p)) << p;
    EXPECT_TRUE(fs::is_directory(dir / "train/.dir.tmp.1.2"));
    EXPECT_EQ(remove_stale_temporaries(dir.path()), 0);
    EXPECT_EQ(remove_stale_temporaries(dir / "missing"), 0);
}

// A write that fails (here: the target name is taken by a folder, which stops root too) throws
// naming the file and leaves no record: the frame is not done.
TEST(DatasetWriter, FailedImageWriteLeavesNoRecord) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    const std::string blocked = layout.mask_path(kSplit, kScene, "mask_visib", 0, 1);
    fs::create_directories(fs::path(blocked) / "x");
    try {
        write_frame(layout, kSplit, kScene, 0, images.files(), frame_record(0));
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), blocked);
    }
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 0));
    EXPECT_FALSE(fs::exists(layout.frame_record_path(kSplit, kScene, 0)));
    EXPECT_TRUE(hidden_entries(layout.scene_dir(kSplit, kScene)).empty());
    EXPECT_EQ(write_scene_files(layout, kSplit, kScene), 0);
}

TEST(DatasetWriter, FailedRecordWriteLeavesNoRecord) {
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    const std::string record = layout.frame_record_path(kSplit, kScene, 0);
    fs::create_directories(fs::path(record) / "x");  // the record's name is a folder
    EXPECT_THROW(write_frame(layout, kSplit, kScene, 0, images.files(), frame_record(0)), Error);
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 0));
    EXPECT_TRUE(hidden_entries(dir.path()).empty());
}

TEST(DatasetWriter, ReadOnlyFolderThrowsAndLeavesNoRecord) {
    if (geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    TempDir dir;
    const DatasetLayout layout = layout_at(dir.path());
    const FrameImages images(1);
    const std::string rgb_dir = layout.scene_dir(kSplit, kScene) + "/rgb";
    fs::create_directories(rgb_dir);
    ASSERT_EQ(chmod(rgb_dir.c_str(), 0555), 0);
    bool threw = false;
    try {
        write_frame(layout, kSplit, kScene, 0, images.files(), frame_record(0));
    } catch (const Error& e) {
        threw = true;
        EXPECT_NE(e.file().find("rgb"), std::string::npos) << e.what();
    }
    chmod(rgb_dir.c_str(), 0755);
    EXPECT_TRUE(threw);
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 0));
    EXPECT_TRUE(folder_entries(rgb_dir).empty());

    // The records' folder read-only: the images are written, the record is not.
    const std::string records = fs::path(layout.frame_record_path(kSplit, kScene, 0)).parent_path();
    fs::create_directories(records);
    ASSERT_EQ(chmod(records.c_str(), 0555), 0);
    EXPECT_THROW(write_frame(layout, kSplit, kScene, 0, images.files(), frame_record(0)), Error);
    chmod(records.c_str(), 0755);
    EXPECT_FALSE(frame_done(layout, kSplit, kScene, 0));
    EXPECT_TRUE(folder_entries(records).empty());
}

}  // namespace
}  // namespace ov9d
