// From materials to BSDF parameters: glTF values pass through, MTL maps as Blender's importer.
#include "ov9d/render/shading.h"

#include <gtest/gtest.h>

#include "ov9d/core/error.h"
#include "ov9d/render/embree_device.h"
#include "ov9d/render/frame_scene.h"
#include "render_test_util.h"

namespace ov9d {
namespace {

ShadingPoint shade_centre(const Mesh& mesh) {
    EmbreeDevice device;
    ShapeBvh shape(device, mesh);
    const SurfaceHit hit = shape.refine_hit(Vec3(0, 0, 100), Vec3(0, 0, -1), 0, 0.3f, 0.3f, 100.0);
    EXPECT_TRUE(hit.refined);
    return shade(shape, hit, RigidTransform{});
}

TEST(Shading, MeshLabScanMtlIsARoughDielectricNotAMirror) {
    Mesh m = test::square_mesh(10);
    m.materials[0].base_color_factor = Eigen::Vector4f(0.6f, 0.5f, 0.4f, 1);
    m.materials[0].specular = Eigen::Vector3f(1, 1, 1);  // Ks 1
    m.materials[0].shininess = 0;                        // Ns 0
    const ShadingPoint sp = shade_centre(m);
    EXPECT_TRUE(sp.bsdf.f0.isApprox(Rgb::Constant(0.08f)));
    EXPECT_FLOAT_EQ(sp.bsdf.roughness, 1.0f);
    EXPECT_FLOAT_EQ(sp.bsdf.metallic, 0.0f);
    EXPECT_TRUE(sp.bsdf.base_color.isApprox(Rgb(0.6f, 0.5f, 0.4f)));
    // Ns 1000 is Blender's smoothest; Ns 250 → 1 − √0.25.
    EXPECT_FLOAT_EQ(roughness_from_phong_exponent(1000), 0.0f);
    EXPECT_FLOAT_EQ(roughness_from_phong_exponent(250), 0.5f);
    EXPECT_FLOAT_EQ(roughness_from_phong_exponent(-5), 1.0f);
}

TEST(Shading, GltfMetallicRoughnessPassesThrough) {
    Mesh m = test::square_mesh(10);
    m.materials[0].base_color_factor = Eigen::Vector4f(0.9f, 0.1f, 0.2f, 1);
    m.materials[0].metallic = 1.0f;
    m.materials[0].roughness = 0.25f;
    const ShadingPoint sp = shade_centre(m);
    EXPECT_TRUE(sp.bsdf.f0.isApprox(Rgb(0.9f, 0.1f, 0.2f)));  // metals: F0 = base colour
    EXPECT_FLOAT_EQ(sp.bsdf.roughness, 0.25f);
    EXPECT_TRUE(sp.ng.isApprox(Vec3::UnitZ()));
    EXPECT_TRUE(sp.p.isApprox(Vec3(0, 0, 0)));
}

}  // namespace
}  // namespace ov9d

namespace ov9d {
namespace {

// An instance's own surfaces replace its mesh's where it is shaded, so one BVH serves objects
// whose surfaces differ from scene to scene.
TEST(Shading, InstanceMaterialsReplaceTheMeshs) {
    Mesh mesh = test::square_mesh(10);
    mesh.materials[0].roughness = 0.9f;
    mesh.materials[0].base_color_factor = Eigen::Vector4f(0.2f, 0.4f, 0.6f, 1);
    EmbreeDevice device;
    const ShapeBvh shape(device, mesh);
    SurfaceHit hit;
    hit.prim = 0;
    hit.material = 0;
    hit.ng_model = hit.ns_model = Vec3::UnitZ();
    std::vector<Material> own = mesh.materials;
    own[0].roughness = 0.1f;
    const ShadingPoint mesh_sp = shade(shape, hit, RigidTransform{});
    const ShadingPoint own_sp = shade(shape, hit, RigidTransform{}, &own);
    EXPECT_FLOAT_EQ(mesh_sp.bsdf.roughness, 0.9f);
    EXPECT_FLOAT_EQ(own_sp.bsdf.roughness, 0.1f);
    EXPECT_EQ(own_sp.bsdf.base_color, mesh_sp.bsdf.base_color);
    // A list that does not match the mesh's is refused when the frame is made.
    std::vector<Material> wrong(2);
    RenderInstance inst{&shape, RigidTransform{}, false, &wrong};
    EXPECT_THROW(FrameScene(device, {inst}), Error);
}

}  // namespace
}  // namespace ov9d
