#include "flat_scene.h"

namespace ov9d::bench {

FlatScene::FlatScene(const EmbreeDevice& device, const Mesh& mesh,
                     const RigidTransform& cam_from_model, RTCBuildQuality quality,
                     RTCSceneFlags flags) {
    scene_ = rtcNewScene(device.get());
    rtcSetSceneFlags(scene_, flags);
    rtcSetSceneBuildQuality(scene_, quality);
    RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          mesh.positions.size()));
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3 p = cam_from_model * mesh.positions[i].cast<double>();
        for (int c = 0; c < 3; ++c) v[3 * i + c] = float(p[c]);
    }
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) idx[3 * i + k] = unsigned(mesh.triangles[i][k]);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
    device.check("cannot build the flat reference scene");
}

FlatScene::~FlatScene() {
    if (scene_) rtcReleaseScene(scene_);
}

}  // namespace ov9d::bench
