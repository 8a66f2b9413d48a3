#include "ov9d/render/frame_scene.h"

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

void set_instance_transform(RTCGeometry geom, const RigidTransform& cam_from_model) {
    if (!is_finite(cam_from_model)) throw Error("render", "instance transform is not finite");
    float xfm[12];  // 3×4 column-major: columns of R, then t
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(cam_from_model.R(r, c));
    for (int r = 0; r < 3; ++r) xfm[9 + r] = static_cast<float>(cam_from_model.t(r));
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(geom);
}

}  // namespace

FrameScene::FrameScene(const EmbreeDevice& device, std::vector<RenderInstance> instances,
                       std::vector<RectLight> rect_lights)
    : device_(device), instances_(std::move(instances)), rect_lights_(std::move(rect_lights)) {
    // Everything that can be wrong is checked before Embree allocates anything: a constructor
    // that throws runs no destructor.
    for (const RenderInstance& inst : instances_) {
        if (!inst.shape) throw Error("render", "instance without a shape");
        if (!is_finite(inst.cam_from_model))
            throw Error("render", "instance transform is not finite");
        if (inst.materials && inst.materials->size() != inst.shape->materials().size())
            throw Error("render", "instance materials do not match its mesh's");
    }
    for (const RectLight& light : rect_lights_)
        if (!(light.area() > 0) || !light.corner.allFinite())
            throw Error("render", "rectangle light has zero area or a non-finite corner");
    // The context filter is only installed by passes that need it (amodal masks of > 30
    // objects); plain traversals pay nothing for the flag.
    scene_ = rtcNewScene(device.get());
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    for (size_t i = 0; i < instances_.size(); ++i) {
        const RenderInstance& inst = instances_[i];
        RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(geom, inst.shape->scene());
        if (inst.scenery) {
            gt_index_.push_back(-1);
            rtcSetGeometryMask(geom, kSceneryMask);
        } else {
            gt_index_.push_back(object_count_);
            rtcSetGeometryMask(geom, object_mask_bit(object_count_));
            object_instances_.push_back(static_cast<int>(i));
            ++object_count_;
        }
        set_instance_transform(geom, inst.cam_from_model);  // finite: checked above
        rtcAttachGeometryByID(scene_, geom, static_cast<unsigned>(i));
        instance_geoms_.push_back(geom);  // kept to move it in set_transforms
    }
    for (size_t l = 0; l < rect_lights_.size(); ++l) {
        const RectLight& light = rect_lights_[l];
        RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_QUAD);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 1));
        const Vec3 corners[4] = {light.corner, light.corner + light.edge_u,
                                 light.corner + light.edge_u + light.edge_v,
                                 light.corner + light.edge_v};
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c) v[3 * k + c] = static_cast<float>(corners[k][c]);
        for (unsigned k = 0; k < 4; ++k) idx[k] = k;
        rtcSetGeometryMask(geom, kLightMask);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(scene_, geom, first_light_geom() + static_cast<unsigned>(l));
        rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene_);
    try {
        device.check("cannot build the frame's scene");
    } catch (...) {
        for (RTCGeometry g : instance_geoms_) rtcReleaseGeometry(g);
        rtcReleaseScene(scene_);
        throw;
    }
}

FrameScene::~FrameScene() {
    for (RTCGeometry g : instance_geoms_) rtcReleaseGeometry(g);
    if (scene_) rtcReleaseScene(scene_);
}

void FrameScene::set_transforms(const std::vector<RigidTransform>& cam_from_model) {
    if (cam_from_model.size() != instances_.size())
        throw Error("render", "set_transforms: expected " + std::to_string(instances_.size()) +
                                  " transforms, got " + std::to_string(cam_from_model.size()));
    for (size_t i = 0; i < instances_.size(); ++i) {
        set_instance_transform(instance_geoms_[i], cam_from_model[i]);
        instances_[i].cam_from_model = cam_from_model[i];
    }
    rtcCommitScene(scene_);
    device_.check("cannot update the frame's scene");
}

}  // namespace ov9d
