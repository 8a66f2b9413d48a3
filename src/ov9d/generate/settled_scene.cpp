#include "ov9d/generate/settled_scene.h"

#include <algorithm>

#include "ov9d/generate/room.h"

namespace ov9d {

std::vector<Material> scene_materials(const Mesh& mesh, const SlotMaterial& surface) {
    std::vector<Material> materials = mesh.materials;
    for (Material& m : materials) {
        const bool metallic = m.metallic > 0 || m.metallic_roughness_texture >= 0;
        m.roughness = float(surface.roughness);
        m.specular_weight = float(std::min(1.0, 2 * surface.specular));
        if (metallic) {
            m.specular = Eigen::Vector3f::Zero();
        } else {
            // The MTL path: F0 = 0.08 · Ks, roughness = 1 − √(Ns / 1000).
            m.specular = Eigen::Vector3f::Constant(float(surface.specular));
            m.shininess = float(1000 * (1 - surface.roughness) * (1 - surface.roughness));
            m.metallic_roughness_texture = -1;
        }
    }
    return materials;
}

SettledScene::SettledScene(const EmbreeDevice& device, const MultiRecipe& recipe,
                           const MultiScene& draw, std::vector<PlacedObject> objects,
                           Texture room_texture)
    : objects_(std::move(objects)),
      room_(room_mesh(recipe.room, std::move(room_texture))),
      ceiling_(ceiling_light_mesh(recipe.lights.ceiling, draw.ceiling.radiance())),
      environment_(Rgb::Zero()) {
    std::stable_partition(objects_.begin(), objects_.end(),
                          [](const PlacedObject& o) { return o.target; });
    room_shape_.emplace(device, room_);
    ceiling_shape_.emplace(device, ceiling_);
    point_light_world_.position = draw.point_light.position_world;
    point_light_world_.intensity = draw.point_light.intensity.cast<float>();
}

FrameSetup SettledScene::frame_setup(const RigidTransform& cam_from_world) const {
    FrameSetup setup;
    for (const PlacedObject& o : objects_)
        setup.instances.push_back(
            {o.object->shape.get(), cam_from_world * o.world_from_model, !o.target, &o.materials});
    setup.instances.push_back({&*room_shape_, cam_from_world, true});
    setup.instances.push_back({&*ceiling_shape_, cam_from_world, true});
    setup.point_lights.push_back(
        {cam_from_world * point_light_world_.position, point_light_world_.intensity});
    setup.environment = &environment_;
    setup.background.kind = Background::Kind::Environment;
    return setup;
}

std::vector<FrameInstance> SettledScene::annotated(const RigidTransform& cam_from_world) const {
    std::vector<FrameInstance> instances;
    for (const PlacedObject& o : objects_)
        if (o.target)
            instances.push_back({&o.object->model.info, cam_from_world * o.world_from_model});
    return instances;
}

std::vector<Vec3> SettledScene::points_of_interest_world() const {
    std::vector<Vec3> points;
    for (const PlacedObject& o : objects_)
        if (o.target) points.push_back(o.world_from_model.t);
    return points;
}

int SettledScene::target_count() const {
    return int(std::count_if(objects_.begin(), objects_.end(),
                             [](const PlacedObject& o) { return o.target; }));
}

}  // namespace ov9d
