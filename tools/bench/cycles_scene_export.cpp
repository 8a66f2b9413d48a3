#include "cycles_scene_export.h"

#include <filesystem>
#include <fstream>
#include <map>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/mesh/texture_image.h"

namespace ov9d::bench {
namespace {

Json rgb_json(const Eigen::Vector3f& c) {
    return Json::array({c.x(), c.y(), c.z()});
}

Json vec_json(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

// Each rectangle as Blender places an area light: its centre, its two axes (unit) and sizes in
// metres, and the direction it emits towards.
Json rect_lights_json(const std::vector<ExportedRectLight>& rects) {
    Json out = Json::array();
    for (const ExportedRectLight& r : rects) {
        const Vec3 centre = r.corner_world_mm + 0.5 * (r.edge_u_world_mm + r.edge_v_world_mm);
        out.push_back({{"centre_m", vec_json(centre * 1e-3)},
                       {"axis_u", vec_json(r.edge_u_world_mm.normalized())},
                       {"axis_v", vec_json(r.edge_v_world_mm.normalized())},
                       {"size_u_m", r.edge_u_world_mm.norm() * 1e-3},
                       {"size_v_m", r.edge_v_world_mm.norm() * 1e-3},
                       {"radiance", vec_json(r.radiance)}});
    }
    return out;
}

// Blender's "Specular" level (F0 = 0.08 · level) of a material as the renderer shades it: a
// dielectric's MTL-style Ks where it has one (scene_materials() puts the drawn level there),
// else half its glTF specular weight (weight 1 = F0 0.04 = level 0.5; 0 = Lambert only).
double specular_level(const Material& m) {
    return m.specular.x() > 0 ? m.specular.x() : 0.5 * m.specular_weight;
}

// The OBJ block of one surface: positions in metres, v flipped back to OBJ's bottom-up rows,
// normals rotated into the world, one `usemtl` per material run.
struct ObjCounts {
    int vertices = 0, uvs = 0, normals = 0;  // written so far: OBJ indexes each list apart
};

void write_surface(std::ofstream& obj, const ExportedSurface& s, ObjCounts* written) {
    const Mesh& m = *s.mesh;
    obj << "o " << s.name << "\n";
    for (const Eigen::Vector3f& p : m.positions) {
        const Vec3 w = s.world_from_model * p.cast<double>() * 1e-3;
        obj << "v " << w.x() << " " << w.y() << " " << w.z() << "\n";
    }
    for (const Eigen::Vector2f& uv : m.corner_uvs)
        obj << "vt " << uv.x() << " " << 1 - uv.y() << "\n";
    for (const Eigen::Vector3f& n : m.corner_normals) {
        const Vec3 w = s.world_from_model.R * n.cast<double>();
        obj << "vn " << w.x() << " " << w.y() << " " << w.z() << "\n";
    }
    int current = -1;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const int material = m.triangle_materials.empty() ? 0 : m.triangle_materials[t];
        if (material != current) {
            obj << "usemtl " << s.name << "_m" << material << "\n";
            current = material;
        }
        obj << "f";
        for (int k = 0; k < 3; ++k) {
            const int corner = int(3 * t) + k + 1;
            obj << " " << written->vertices + m.triangles[t][k] + 1;
            if (m.has_uvs() || m.has_normals()) obj << "/";
            if (m.has_uvs()) obj << written->uvs + corner;
            if (m.has_normals()) obj << "/" << written->normals + corner;
        }
        obj << "\n";
    }
    written->vertices += int(m.positions.size());
    written->uvs += int(m.corner_uvs.size());
    written->normals += int(m.corner_normals.size());
}

}  // namespace

std::string write_cycles_scene(const std::string& dir, const std::vector<ExportedSurface>& surfaces,
                               const ExportedLights& lights, const Camera& camera,
                               const ExportedRender& render) {
    std::filesystem::create_directories(dir);
    std::ofstream obj(dir + "/scene.obj");
    obj.precision(9);
    Json materials = Json::object();
    std::map<const Texture*, std::string> texture_files;
    ObjCounts written;
    for (const ExportedSurface& s : surfaces) {
        write_surface(obj, s, &written);
        std::vector<bool> used(s.materials->size(), s.mesh->triangle_materials.empty());
        for (int material : s.mesh->triangle_materials) used.at(size_t(material)) = true;
        for (size_t i = 0; i < s.materials->size(); ++i) {
            if (!used[i]) continue;  // no `usemtl` names it: Blender makes no material for it
            const Material& m = (*s.materials)[i];
            Json j = {{"base_color", rgb_json(m.base_color_factor.head<3>())},
                      {"metallic", m.metallic},
                      {"roughness", m.roughness},
                      {"specular", specular_level(m)},
                      {"emission", rgb_json(m.emission)}};
            if (m.base_color_texture >= 0) {
                const Texture* texture = &s.mesh->textures.at(size_t(m.base_color_texture));
                auto it = texture_files.find(texture);
                if (it == texture_files.end()) {
                    const std::string file =
                        dir + "/tex_" + std::to_string(texture_files.size()) + ".png";
                    write_texture_png(*texture, file);
                    it = texture_files.emplace(texture, file).first;
                }
                j["texture"] = it->second;
            }
            materials[s.name + "_m" + std::to_string(i)] = j;
        }
    }
    if (!obj) throw Error(dir + "/scene.obj", "could not be written");
    const RigidTransform world_from_cam = camera.cam_from_world.inverse();
    Json rows = Json::array();
    for (int r = 0; r < 3; ++r)
        rows.push_back({world_from_cam.R(r, 0), world_from_cam.R(r, 1), world_from_cam.R(r, 2),
                        world_from_cam.t(r) * 1e-3});
    rows.push_back({0.0, 0.0, 0.0, 1.0});
    Json scene = {{"obj", dir + "/scene.obj"},
                  {"materials", materials},
                  {"rect_lights", rect_lights_json(lights.rects)},
                  {"world", {{"radiance", vec_json(lights.world_radiance)}}},
                  {"camera",
                   {{"width", camera.width},
                    {"height", camera.height},
                    {"fx", camera.K(0, 0)},
                    {"fy", camera.K(1, 1)},
                    {"cx", camera.K(0, 2)},
                    {"cy", camera.K(1, 2)},
                    {"world_from_cam_opencv", rows}}},
                  {"max_bounces", render.max_bounces},
                  {"clamp_indirect", render.clamp_indirect}};
    if (lights.point)
        scene["point_light"] = {{"position_m", vec_json(lights.point->position_world_mm * 1e-3)},
                                {"color", vec_json(lights.point->color)},
                                {"power_w", lights.point->power_w}};
    if (lights.camera_background) scene["world"]["camera"] = vec_json(*lights.camera_background);
    const std::string path = dir + "/scene.json";
    std::ofstream(path) << scene.dump(1);
    return path;
}

}  // namespace ov9d::bench
