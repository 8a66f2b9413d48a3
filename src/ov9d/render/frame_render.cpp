#include "ov9d/render/frame_render.h"

#include "ov9d/core/error.h"
#include "ov9d/core/stopwatch.h"

namespace ov9d {

namespace {

MaskImage mask_image(std::vector<std::uint8_t> pixels, int width, int height) {
    MaskImage mask;
    mask.width = width;
    mask.height = height;
    mask.channels = 1;
    mask.pixels = std::move(pixels);
    return mask;
}

}  // namespace

SceneGtInfo scene_gt_info_of(const ObjectGt& object) {
    SceneGtInfo info;
    info.bbox_obj = object.bbox_obj;
    info.bbox_visib = object.bbox_visib;
    info.px_count_all = object.px_count_all;
    info.px_count_valid = object.px_count_valid;
    info.px_count_visib = object.px_count_visib;
    info.visib_fract = object.visib_fract;
    return info;
}

FrameImages render_frame(const EmbreeDevice& device, const FrameSetup& setup, const Camera& camera,
                         const RenderSettings& settings) {
    if (!setup.environment) throw Error("render", "frame has no environment");
    // Checked here too, so a bad setting fails before the GT pass has spent its time.
    if (settings.spp < 1) throw Error("render", "samples per pixel must be at least 1");
    if (settings.max_depth < 1) throw Error("render", "max depth must be at least 1");

    FrameImages out;
    out.width = camera.width;
    out.height = camera.height;

    auto start = SteadyClock::now();
    const FrameScene scene(device, setup.instances, setup.rect_lights);
    const LightSet lights(scene, setup.point_lights, *setup.environment);
    out.timings.scene_s = seconds_since(start);

    start = SteadyClock::now();
    GtImages gt = render_gt(scene, camera);
    out.timings.gt_s = seconds_since(start);

    start = SteadyClock::now();
    out.rgb_linear =
        render_rgb(scene, camera, lights, *setup.environment, setup.background, settings);
    out.timings.rgb_s = seconds_since(start);
    out.dropped_samples = out.rgb_linear.dropped_samples;

    out.rgb8.width = camera.width;
    out.rgb8.height = camera.height;
    out.rgb8.channels = 3;
    out.rgb8.pixels = out.rgb_linear.srgb8();

    out.nocs.width = gt.width;
    out.nocs.height = gt.height;
    out.nocs.visible.resize(gt.gt_index.size());
    for (size_t p = 0; p < gt.gt_index.size(); ++p) out.nocs.visible[p] = gt.gt_index[p] >= 0;
    out.nocs.nocs = std::move(gt.nocs);
    out.depth_mm = std::move(gt.depth_mm);

    for (ObjectGt& object : gt.objects) {
        ObjectImages images;
        images.gt_info = scene_gt_info_of(object);
        images.mask = mask_image(std::move(object.amodal), gt.width, gt.height);
        images.mask_visib = mask_image(std::move(object.visible), gt.width, gt.height);
        out.objects.push_back(std::move(images));
    }
    return out;
}

}  // namespace ov9d
