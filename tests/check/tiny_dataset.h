// A hand-built BOP dataset for the check tests, every number worked out here rather than by
// the renderer: a 20 mm cube 500 mm in front of an 8×6 camera (fx = fy = 100, cx = 4, cy = 3).
// Its front face (model z = −10, camera z = 490) is hit by the centre rays of pixels u 2..5,
// v 1..4; the rays of the other pixels miss the cube (|x| at z = 490 is 12.25 mm or more).
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "../cli/run_cli.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d::check_test {

constexpr int kW = 8, kH = 6;
constexpr double kF = 100, kCx = 4, kCy = 3, kDepthScale = 0.1;
constexpr double kHalf = 10, kTz = 500;  // cube half size, its centre's camera z (mm)

inline double cube_diagonal() {
    return std::sqrt(3.0) * 2 * kHalf;
}

// The model-frame point the ray through continuous pixel position (px, py) hits on the front
// face, or false.
inline bool front_face_hit(double px, double py, Vec3* p_model) {
    const double z = kTz - kHalf;
    const Vec3 p_cam((px - kCx) / kF * z, (py - kCy) / kF * z, z);
    if (std::abs(p_cam.x()) > kHalf || std::abs(p_cam.y()) > kHalf) return false;
    *p_model = p_cam - Vec3(0, 0, kTz);
    return true;
}

inline std::string cube_ply() {
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
        "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 8; ++i)
        ply += std::to_string(i & 1 ? kHalf : -kHalf) + " " +
               std::to_string(i & 2 ? kHalf : -kHalf) + " " +
               std::to_string(i & 4 ? kHalf : -kHalf) + "\n";
    const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                              {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces)
        ply += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
               std::to_string(f[2]) + "\n";
    return ply;
}

struct TinyOptions {
    // Where each pixel's NOCS is taken: 0.5 = its centre (right); 0 = its corner (wrong).
    double nocs_pixel_offset = 0.5;
};

// Writes scene `scene` (train/<scene>) with one image (im 0) and one instance; the dataset
// files too.
inline void write_tiny_scene(const std::string& root, const std::string& scene,
                             const TinyOptions& opt = {}) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(root) / "train" / scene;
    for (const char* folder : {"rgb", "depth", "mask", "mask_visib", "nocs"})
        fs::create_directories(dir / folder);
    fs::create_directories(fs::path(root) / "models");

    CameraJson camera;
    camera.fx = camera.fy = kF;
    camera.cx = kCx;
    camera.cy = kCy;
    camera.width = kW;
    camera.height = kH;
    camera.depth_scale = kDepthScale;
    write_camera_json(root + "/camera.json", camera);
    ObjectInfo info;
    info.obj_id = 1;
    info.bbox_min_mm = Vec3::Constant(-kHalf);
    info.bbox_size_mm = Vec3::Constant(2 * kHalf);
    info.diameter_mm = cube_diagonal();
    write_models_info(root + "/models/models_info.json", {{1, info}});
    test::write_text(root + "/models/obj_000001.ply", cube_ply());

    std::vector<float> depth_mm(kW * kH, 0.0f);
    MaskImage mask{kW, kH, 1, std::vector<std::uint8_t>(kW * kH, 0)};
    NocsMap nocs{kW, kH, std::vector<Eigen::Vector3f>(kW * kH, Eigen::Vector3f::Zero()),
                 std::vector<std::uint8_t>(kW * kH, 0)};
    SceneGtInfo gt_info;
    int min_x = kW, min_y = kH, max_x = -1, max_y = -1;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            Vec3 p_model;
            if (!front_face_hit(x + 0.5, y + 0.5, &p_model)) continue;
            const size_t i = size_t(y) * kW + x;
            depth_mm[i] = float(kTz - kHalf);
            mask.pixels[i] = 255;
            Vec3 p_nocs_model = p_model;
            front_face_hit(x + opt.nocs_pixel_offset, y + opt.nocs_pixel_offset, &p_nocs_model);
            nocs.nocs[i] = (p_nocs_model / cube_diagonal() + Vec3::Constant(0.5)).cast<float>();
            nocs.visible[i] = 1;
            ++gt_info.px_count_visib;
            min_x = std::min(min_x, x), max_x = std::max(max_x, x);
            min_y = std::min(min_y, y), max_y = std::max(max_y, y);
        }
    gt_info.px_count_all = gt_info.px_count_valid = gt_info.px_count_visib;
    gt_info.visib_fract = 1.0;
    gt_info.bbox_obj = gt_info.bbox_visib = {min_x, min_y, max_x - min_x, max_y - min_y};

    write_rgb_image((dir / "rgb/000000.png").string(),
                    Rgb8Image{kW, kH, 3, std::vector<std::uint8_t>(kW * kH * 3, 128)});
    write_depth_png((dir / "depth/000000.png").string(),
                    depth_mm_to_png(depth_mm, kW, kH, kDepthScale));
    write_mask_png((dir / "mask/000000_000000.png").string(), mask);
    write_mask_png((dir / "mask_visib/000000_000000.png").string(), mask);
    write_nocs_png((dir / "nocs/000000.png").string(), nocs);

    SceneCamera scene_camera;
    scene_camera.K << kF, 0, kCx, 0, kF, kCy, 0, 0, 1;
    scene_camera.depth_scale = kDepthScale;
    write_scene_camera((dir / "scene_camera.json").string(), {{0, scene_camera}});
    SceneGtInstance gt;
    gt.obj_id = 1;
    gt.cam_from_model.t = Vec3(0, 0, kTz);
    write_scene_gt((dir / "scene_gt.json").string(), {{0, {gt}}});
    write_scene_gt_info((dir / "scene_gt_info.json").string(), {{0, {gt_info}}});
}

}  // namespace ov9d::check_test
