// A reference scene for the ceiling: the mesh's triangles put straight into the camera frame in
// one Embree scene, no instance level and no scene flags. Tracing it shows what the FrameScene's
// instance indirection and context-filter flag cost on top of the bare BVH.
#pragma once

#include <embree3/rtcore.h>

#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"
#include "ov9d/render/embree_device.h"

namespace ov9d::bench {

class FlatScene {
  public:
    // Build quality high by default, as ShapeBvh's, so only the indirection differs; `flags`
    // lets one of FrameScene's scene flags back in, to price it alone.
    FlatScene(const EmbreeDevice& device, const Mesh& mesh, const RigidTransform& cam_from_model,
              RTCBuildQuality quality = RTC_BUILD_QUALITY_HIGH,
              RTCSceneFlags flags = RTC_SCENE_FLAG_NONE);
    ~FlatScene();
    FlatScene(const FlatScene&) = delete;
    FlatScene& operator=(const FlatScene&) = delete;

    RTCScene scene() const { return scene_; }

  private:
    RTCScene scene_ = nullptr;
};

}  // namespace ov9d::bench
