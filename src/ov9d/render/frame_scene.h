// One frame's scene, in the camera frame: instances of shared BVHs (only their transforms change
// from frame to frame) and the area lights' geometry. Ray masks tell the passes apart:
// object instance g has bit (g mod 30), scenery (a ground plane, a backdrop) bit 30, lights bit 31.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/shape_bvh.h"

namespace ov9d {

struct RenderInstance {
    const ShapeBvh* shape = nullptr;
    RigidTransform cam_from_model;
    bool scenery = false;  // seen and lit, but not an annotated object (no mask, no NOCS)
    // This instance's own surfaces, in place of its mesh's (same count and order; textures are
    // still the mesh's): one BVH serves objects whose surfaces a scene draws anew. The light
    // sampler reads emission from the same list.
    const std::vector<Material>* materials = nullptr;
};

// A one-sided rectangle light: emits `radiance` from the side its normal (edge_u × edge_v)
// faces; both edges in mm, camera frame.
struct RectLight {
    Vec3 corner = Vec3::Zero();
    Vec3 edge_u = Vec3::UnitX();
    Vec3 edge_v = Vec3::UnitY();
    Eigen::Vector3f radiance{1, 1, 1};
    bool two_sided = false;

    Vec3 normal() const { return edge_u.cross(edge_v).normalized(); }
    double area() const { return edge_u.cross(edge_v).norm(); }
};

constexpr unsigned kSceneryMask = 1u << 30;
constexpr unsigned kLightMask = 1u << 31;
constexpr unsigned kObjectsMask = (1u << 30) - 1;
constexpr unsigned kSolidMask = kObjectsMask | kSceneryMask;  // what blocks and is seen
inline unsigned object_mask_bit(int gt_index) {
    return 1u << (gt_index % 30);
}

class FrameScene {
  public:
    FrameScene(const EmbreeDevice& device, std::vector<RenderInstance> instances,
               std::vector<RectLight> rect_lights = {});
    ~FrameScene();
    FrameScene(const FrameScene&) = delete;
    FrameScene& operator=(const FrameScene&) = delete;

    // Moves instances (same count and shapes) and recommits; the BVHs are not rebuilt.
    void set_transforms(const std::vector<RigidTransform>& cam_from_model);

    RTCScene scene() const { return scene_; }
    const std::vector<RenderInstance>& instances() const { return instances_; }
    const std::vector<RectLight>& rect_lights() const { return rect_lights_; }
    // Instance index → gt index (objects in order, scenery −1); and the reverse.
    int gt_index(int instance) const { return gt_index_[instance]; }
    int object_count() const { return object_count_; }
    const std::vector<int>& object_instances() const { return object_instances_; }
    // Embree geometry id of the first rect light; lights follow the instances.
    unsigned first_light_geom() const { return static_cast<unsigned>(instances_.size()); }

  private:
    const EmbreeDevice& device_;
    RTCScene scene_ = nullptr;
    std::vector<RTCGeometry> instance_geoms_;
    std::vector<RenderInstance> instances_;
    std::vector<RectLight> rect_lights_;
    std::vector<int> gt_index_;
    std::vector<int> object_instances_;
    int object_count_ = 0;
};

}  // namespace ov9d
