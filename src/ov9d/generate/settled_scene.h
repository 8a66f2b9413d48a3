// One scene of a multi-object dataset after physics, ready for its captures: the objects where
// they came to rest (the targets that stayed in the room annotated, in slot order; distractors
// as scenery), each with the surface the scene drew for it, in the room with its texture, lit
// by the ceiling panel and the point light. Cameras change; nothing else does.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "ov9d/generate/dataset_session.h"
#include "ov9d/generate/object_library.h"
#include "ov9d/render/environment.h"
#include "ov9d/render/frame_render.h"
#include "ov9d/scene/multi_scene.h"

namespace ov9d {

// An object of the scene where physics left it (world frame: z up, floor at z = 0, mm).
struct PlacedObject {
    const LoadedObject* object = nullptr;
    std::vector<Material> materials;  // its mesh's, with the scene's roughness and specular
    RigidTransform world_from_model;
    bool target = true;  // annotated (a distractor is not)
};

// The mesh's materials with Blender's roughness and "Specular" level s (F0 = 0.08 s) of the
// scene. A dielectric takes s exactly through the MTL-style specular colour; a metallic one keeps
// its metalness and gets the glTF specular weight min(1, 2 s) (the renderer's F0 0.04 at most).
std::vector<Material> scene_materials(const Mesh& mesh, const SlotMaterial& surface);

class SettledScene {
  public:
    SettledScene(const EmbreeDevice& device, const MultiRecipe& recipe, const MultiScene& draw,
                 std::vector<PlacedObject> objects, Texture room_texture);
    SettledScene(const SettledScene&) = delete;
    SettledScene& operator=(const SettledScene&) = delete;

    // The frame a camera at cam_from_world sees; points into this scene.
    FrameSetup frame_setup(const RigidTransform& cam_from_world) const;
    // The annotated objects of that frame, in its gt order (FrameSetup's first instances).
    std::vector<FrameInstance> annotated(const RigidTransform& cam_from_world) const;
    // The targets' bbox centres (their model origins), where cameras look.
    std::vector<Vec3> points_of_interest_world() const;
    int target_count() const;

  private:
    std::vector<PlacedObject> objects_;  // targets first, then distractors
    Mesh room_, ceiling_;
    std::optional<ShapeBvh> room_shape_, ceiling_shape_;
    PointLight point_light_world_;
    Environment environment_;  // black: the room is closed
};

}  // namespace ov9d
