// BoxTextured.glb through the whole renderer: every face shows its part of the texture the right
// way up. The expectation comes from the texture itself, sampled at UVs the test interpolates on
// its own from the mesh's corners.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "ov9d/mesh/load_mesh.h"
#include "ov9d/mesh/model.h"
#include "ov9d/render/color.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/render/path_tracer.h"
#include "ov9d/render/shape_bvh.h"

namespace ov9d {
namespace {

// The texel (linear RGB) at a model-frame point on the mesh, by an independent point-in-triangle
// search and barycentric UV interpolation; `flip_v` gives the wrong-way-up answer.
std::optional<Rgb> texel_at(const Mesh& mesh, const Vec3& p, bool flip_v) {
    const Texture& tex = mesh.textures.at(mesh.materials.at(0).base_color_texture);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Vec3 a = mesh.positions[mesh.triangles[t][0]].cast<double>();
        const Vec3 b = mesh.positions[mesh.triangles[t][1]].cast<double>();
        const Vec3 c = mesh.positions[mesh.triangles[t][2]].cast<double>();
        const Vec3 n = (b - a).cross(c - a);
        if (std::abs(n.normalized().dot(p - a)) > 1e-3) continue;
        const double area = n.norm();
        const double wa = (c - b).cross(p - b).dot(n) / (area * area);
        const double wb = (a - c).cross(p - c).dot(n) / (area * area);
        const double wc = 1 - wa - wb;
        if (wa < -1e-6 || wb < -1e-6 || wc < -1e-6) continue;
        const Eigen::Vector2f* uv = &mesh.corner_uvs[3 * t];
        Eigen::Vector2d q =
            wa * uv[0].cast<double>() + wb * uv[1].cast<double>() + wc * uv[2].cast<double>();
        if (flip_v) q.y() = 1 - q.y();
        q -= q.array().floor().matrix();  // BoxTextured's UVs leave [0, 1]: its sampler repeats
        const int x = std::clamp(int(q.x() * tex.width), 0, tex.width - 1);
        const int y = std::clamp(int(q.y() * tex.height), 0, tex.height - 1);
        const std::uint8_t* px = &tex.texels[(size_t(y) * tex.width + x) * tex.channels];
        return Rgb(srgb8_to_linear(px[0]), srgb8_to_linear(px[1]), srgb8_to_linear(px[2]));
    }
    return std::nullopt;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= a.size(), mb /= b.size();
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

TEST(TextureOrientation, BoxTexturedFacesShowTheirTextureTheRightWayUp) {
    const Model model =
        canonicalize(load_mesh(std::string(OV9D_TEST_DATA) + "/meshes/BoxTextured.glb"), 100.0);
    ASSERT_TRUE(model.mesh.textured());
    EmbreeDevice device;
    ShapeBvh box(device, model.mesh);
    Camera cam;
    cam.width = 96;
    cam.height = 96;
    cam.K << 300, 0, 48, 0, 300, 48, 0, 0, 1;
    // Each face seen head-on from 400 mm, camera "up" (−y in the image) along a model axis.
    struct View {
        Vec3 normal, up;
    };
    const View views[] = {{Vec3::UnitX(), Vec3::UnitY()},  {-Vec3::UnitX(), Vec3::UnitY()},
                          {Vec3::UnitZ(), Vec3::UnitY()},  {-Vec3::UnitZ(), Vec3::UnitY()},
                          {Vec3::UnitY(), -Vec3::UnitZ()}, {-Vec3::UnitY(), Vec3::UnitZ()}};
    for (const View& view : views) {
        SCOPED_TRACE(view.normal.transpose());
        // Camera axes in the model frame: z looks along −normal, y down = −up, x = y × z.
        Mat3 model_from_cam_R;
        const Vec3 z = -view.normal, y = -view.up, x = y.cross(z);
        model_from_cam_R << x, y, z;
        const RigidTransform model_from_cam{model_from_cam_R, view.normal * 400.0};
        const RigidTransform cam_from_model = model_from_cam.inverse();
        FrameScene scene(device, {{&box, cam_from_model, false}});
        const Environment env(Rgb(1, 1, 1));
        const LightSet lights(scene, {}, env);
        RenderSettings settings;
        settings.spp = 16;
        const RgbImage rgb = render_rgb(scene, cam, lights, env, Background{}, settings);
        const GtImages gt = render_gt(scene, cam);

        std::vector<double> rendered, expected, flipped;
        for (int v = 0; v < cam.height; ++v)
            for (int u = 0; u < cam.width; ++u) {
                const size_t p = gt.pixel(u, v);
                if (gt.gt_index[p] != 0) continue;
                const Vec3 p_model =
                    model_from_cam * cam.back_project(Vec2(u + 0.5, v + 0.5), gt.depth_mm[p]);
                auto right = texel_at(model.mesh, p_model, false);
                auto wrong = texel_at(model.mesh, p_model, true);
                ASSERT_TRUE(right && wrong);
                for (int c = 0; c < 3; ++c) {
                    rendered.push_back(rgb.linear[p][c]);
                    expected.push_back((*right)[c]);
                    flipped.push_back((*wrong)[c]);
                }
            }
        ASSERT_GT(rendered.size(), 3u * 2000);
        // Lit by a white furnace, a Lambert face's radiance is its albedo (plus a little
        // specular), pixel by pixel.
        EXPECT_GT(correlation(rendered, expected), 0.9);
        EXPECT_LT(correlation(rendered, flipped), 0.6);
    }
}

}  // namespace
}  // namespace ov9d
