// A one-frame dataset: one object, one view — the quickest way to see what a mesh renders like
// and to check a dataset's conventions end to end. The same dataset session as the
// single-object datasets, with one fixed, documented view instead of a recipe's random ones.
#pragma once

#include <cstdint>
#include <string>

#include "ov9d/io/bop_scene.h"

namespace ov9d {

struct FrameDatasetJob {
    std::string mesh;          // mesh file
    std::string unit;          // "mm", "cm", "m"; "" = not given
    double scale_to_mm = 0.0;  // 0 = not given (excludes unit)
    std::string out;
    std::string name;      // "" = the mesh file's stem, lower case, spaces as '_'
    std::string category;  // "" = category_of_object_name(name)
    int spp = 64;
    std::uint64_t seed = 0;
    double distance = 4.0;  // in bbox diagonals, from the object's centre
    double azimuth_deg = 30.0;
    double elevation_deg = 25.0;
    int width = 0, height = 0;  // 0: YCB-V's 640×480
    std::string rgb = "png";
    int max_depth = 4;
    bool force = false;
};

struct FrameDatasetReport {
    std::string name;
    int width = 0, height = 0;
    int vertices = 0, triangles = 0;
    Vec3 size_mm = Vec3::Zero();
    std::string unit;        // the unit the mesh was read in, and why ("unit: m (glTF: …)")
    SceneGtInfo gt_info;     // of the object
    double depth_scale = 0;  // the frame's: 0.1, or more when its farthest depth needs it
    std::int64_t dropped_samples = 0;  // NaN or infinite radiance samples, counted as black
    double load_s = 0, bvh_s = 0, gt_s = 0, rgb_s = 0, write_s = 0, wall_s = 0;
};

// Renders the frame into job.out (train/<name>_000/ in BOP's layout, the root files, and
// preview.png: RGB, depth, mask and NOCS side by side). The object stands at the world origin in
// its model frame (y up); the camera, with YCB-V's intrinsics (scaled to width × height), looks
// at its centre from distance × bbox diagonal at the given azimuth and elevation; one square
// light of side = diagonal hangs 3 diagonals above it, in a grey sky of radiance 0.3.
// Validates the job before reading or writing anything; throws ov9d::Error on bad input, a
// refused output folder (one not made by `render frame`, or holding another object's frame,
// unless forced) or a failed write.
FrameDatasetReport render_frame_dataset(const FrameDatasetJob& job);

}  // namespace ov9d
