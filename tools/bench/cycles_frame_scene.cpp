#include "cycles_frame_scene.h"

#include <algorithm>
#include <cctype>

#include "ov9d/mesh/load_mesh.h"

namespace ov9d::bench {

Model load_model(const std::string& path, double scale_to_mm) {
    return canonicalize(load_mesh(path), scale_to_mm);
}

Mat3 blender_world_from_model(const std::string& path) {
    std::string ext = path.substr(path.find_last_of('.') + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == "obj") return axis_angle(Vec3::UnitX(), M_PI / 2);  // (x, y, z) → (x, −z, y)
    return Mat3::Identity();
}

RigidTransform look_at_cam_from_world(const Vec3& eye, const Vec3& target, const Vec3& up) {
    const Vec3 forward = (target - eye).normalized();   // camera z
    const Vec3 right = forward.cross(up).normalized();  // camera x
    const Vec3 down = forward.cross(right);             // camera y
    Mat3 world_from_cam_R;
    world_from_cam_R << right, down, forward;
    const RigidTransform world_from_cam{world_from_cam_R, eye};
    return world_from_cam.inverse();
}

CyclesFrame cycles_frame(const Mat3& world_from_model, const Vec3& bbox_size_mm) {
    CyclesFrame f;
    f.diag_mm = bbox_size_mm.norm();
    const Vec3 centre = Vec3::Zero();  // the canonical model's origin, placed at the world origin
    // cycles_frame.py: location = centre + d·(0.6, −0.6, 0.53), d = 4·diag (not normalised).
    const double d = 4.0 * f.diag_mm;
    const Vec3 eye = centre + d * Vec3(0.6, -0.6, 0.53);
    f.cam_from_world = look_at_cam_from_world(eye, centre, Vec3::UnitZ());
    f.cam_from_model = f.cam_from_world * RigidTransform{world_from_model, Vec3::Zero()};

    // Blender's square area light: side diag, at centre + (0, 0, 3·diag), emitting down (−z).
    // Cycles gives an area light of power P watts the radiance P / (4·area) (its eval factor
    // 0.25 / area); the script's P = 2000·diag², area = diag², so the radiance is 500.
    const Vec3 light_centre = centre + Vec3(0, 0, 3.0 * f.diag_mm);
    const Vec3 edge_u = f.diag_mm * Vec3::UnitY(), edge_v = f.diag_mm * Vec3::UnitX();  // u×v = −z
    const Vec3 corner_world = light_centre - 0.5 * edge_u - 0.5 * edge_v;
    f.light.corner = f.cam_from_world * corner_world;
    f.light.edge_u = f.cam_from_world.rotate(edge_u);
    f.light.edge_v = f.cam_from_world.rotate(edge_v);
    f.light.radiance = Rgb::Constant(2000.0f / 4.0f);
    // The world: a Background node of Blender's default colour 0.05 at strength 0.5.
    f.world_radiance = Rgb::Constant(0.05f * 0.5f);
    return f;
}

Camera blender_camera() {
    Camera cam = ycbv_camera();
    const double fx = cam.fx();
    cam.K << fx, 0.0, cam.width / 2.0, 0.0, fx, cam.height / 2.0, 0.0, 0.0, 1.0;
    return cam;
}

}  // namespace ov9d::bench
