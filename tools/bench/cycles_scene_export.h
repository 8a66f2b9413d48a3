// A recipe frame written for Blender: one Wavefront OBJ of every surface in the world frame
// (metres), its textures as PNGs, and a JSON of what OBJ cannot say (each material's Principled
// BSDF inputs, the lights, the world, the camera) for cycles_multi.py.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ov9d/core/camera.h"
#include "ov9d/core/transform.h"
#include "ov9d/mesh/mesh.h"

namespace ov9d::bench {

// A mesh placed in the world with the materials it renders with.
struct ExportedSurface {
    std::string name;  // unique; the OBJ object and its materials are named after it
    const Mesh* mesh = nullptr;
    const std::vector<Material>* materials = nullptr;  // as many as the mesh's
    RigidTransform world_from_model;                   // mm
};

struct ExportedPointLight {
    Vec3 position_world_mm = Vec3::Zero();
    Vec3 color = Vec3::Ones();
    double power_w = 0;  // Blender's Watts
};

// A one-sided rectangle emitting `radiance` towards edge_u × edge_v (ov9d's RectLight).
struct ExportedRectLight {
    Vec3 corner_world_mm = Vec3::Zero();
    Vec3 edge_u_world_mm = Vec3::UnitX();  // edges at right angles
    Vec3 edge_v_world_mm = Vec3::UnitY();
    Vec3 radiance = Vec3::Ones();
};

struct ExportedLights {
    std::optional<ExportedPointLight> point;
    std::vector<ExportedRectLight> rects;
    Vec3 world_radiance = Vec3::Zero();     // a constant environment lighting the scene
    std::optional<Vec3> camera_background;  // what camera rays see instead of the world
};

struct ExportedRender {
    int max_bounces = 0;  // Cycles' (ov9d's max_depth − 2: tools/bench/README.md)
    double clamp_indirect = 0;
};

// Writes <dir>/scene.obj, <dir>/scene.json and <dir>/tex_<n>.png; returns scene.json's path.
std::string write_cycles_scene(const std::string& dir, const std::vector<ExportedSurface>& surfaces,
                               const ExportedLights& lights, const Camera& camera,
                               const ExportedRender& render);

}  // namespace ov9d::bench
