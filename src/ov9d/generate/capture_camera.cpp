#include "ov9d/generate/capture_camera.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/render/gt_passes.h"
#include "ov9d/scene/multi_scene.h"

namespace ov9d {
namespace {

// The nearest surface along any pixel's ray (mm): the recipe keeps cameras off the objects.
double nearest_surface_mm(const GtImages& gt, const Camera& camera) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int v = 0; v < gt.height; ++v)
        for (int u = 0; u < gt.width; ++u) {
            const float z = gt.depth_mm[gt.pixel(u, v)];
            if (z > 0)
                nearest = std::min(nearest, back_project_pixel_centre(camera.K, u, v, z).norm());
        }
    return nearest;
}

}  // namespace

Camera accepted_capture_camera(const EmbreeDevice& device, const MultiRecipe& recipe,
                               const SettledScene& scene, std::uint64_t seed, int scene_index,
                               int capture) {
    const CapturesRecipe& rules = recipe.captures;
    for (int attempt = 0; attempt < rules.max_attempts; ++attempt) {
        const CaptureDraw draw = sample_capture(recipe, seed, scene_index, capture, attempt,
                                                scene.points_of_interest_world());
        Camera camera = recipe.camera;
        camera.cam_from_world = draw.cam_from_world;
        const FrameSetup setup = scene.frame_setup(draw.cam_from_world);
        const FrameScene frame_scene(device, setup.instances, setup.rect_lights);
        const GtImages gt = render_gt(frame_scene, camera);
        std::vector<double> visible;
        for (const ObjectGt& object : gt.objects) visible.push_back(object.visib_fract);
        if (capture_accepted(rules, nearest_surface_mm(gt, camera), visible)) return camera;
    }
    throw Error(recipe.source,
                "scene " + std::to_string(scene_index) + ", capture " + std::to_string(capture) +
                    ": no camera in " + std::to_string(rules.max_attempts) +
                    " attempts had nothing nearer than " +
                    std::to_string(int(rules.min_obstacle_distance_mm)) + " mm and " +
                    std::to_string(rules.min_visible_objects) + " object(s) at least " +
                    std::to_string(rules.min_visible_fraction) + " visible");
}

}  // namespace ov9d
