#include "ov9d/shard/instance_sample.h"

#include <filesystem>
#include <optional>

#include "ov9d/core/error.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"
#include "ov9d/shard/mask_rle.h"
#include "ov9d/shard/sample_key.h"

namespace ov9d {
namespace {

// "visib_fract 0.15 <= 0.2" → "visib_fract": the reason's kind, for counts.
std::string reason_kind(const std::string& reason) {
    return reason.rfind("not visible", 0) == 0 ? "not visible" : reason.substr(0, reason.find(' '));
}

template <typename T>
ShardMember png_member(const char* suffix, const Image<T>& image, const std::string& source) {
    return {suffix, encode_png_fast(image, suffix, source)};
}

ShardMember crop_masks_member(const SampleSource& source, const SceneData& scene, int im_id,
                              int gt_index, const CropBox& box, int out_size, const char* folder) {
    const std::string path =
        scene.layout(im_id).mask_path(scene.split, scene.name, folder, im_id, gt_index);
    const MaskImage crop = crop_nearest(read_mask_png(path), box, out_size);
    return json_member(std::string(folder) + ".json", Json{{"0", to_json(encode_mask_rle(crop))}});
}

// The whole frame's images, decoded once for all its instances.
struct FrameImages {
    Rgb8Image rgb;
    DepthImage depth;
    std::optional<NocsPngImage> nocs;
};

FrameImages read_frame_images(const SampleSource& source, const SceneData& scene, int im_id) {
    const DatasetLayout& layout = scene.layout(im_id);
    const std::string rgb = find_rgb_path(layout, scene.split, scene.name, im_id);
    if (rgb.empty())
        throw Error(layout.rgb_path(scene.split, scene.name, im_id),
                    "missing (no .png, .jpg or .jpeg)");
    FrameImages images;
    images.rgb = read_rgb_image(rgb);
    images.depth = read_depth_png(layout.depth_path(scene.split, scene.name, im_id));
    const std::string nocs = layout.nocs_path(scene.split, scene.name, im_id);
    std::error_code ec;
    if (std::filesystem::is_regular_file(nocs, ec)) images.nocs = read_nocs_png(nocs);
    return images;
}

ShardSample crop_sample(const SampleSource& source, const SceneData& scene, int im_id, int gt_index,
                        const FrameImages& images, const InstanceCropSettings& settings) {
    const SceneGtInfo& info = scene.info(im_id, gt_index);
    const SceneGtInstance& instance = scene.instances(im_id)[size_t(gt_index)];
    const CropBox box = instance_crop_box(info.bbox_visib, settings);
    const int n = settings.out_size;
    const std::string key = instance_sample_key(scene.name, im_id, gt_index);
    ShardSample sample;
    sample.key = key;
    sample.members.push_back(png_member("rgb.png", crop_bilinear(images.rgb, box, n), key));
    sample.members.push_back(png_member("depth.png", crop_nearest(images.depth, box, n), key));
    if (images.nocs)
        sample.members.push_back(png_member("nocs.png", crop_nearest(*images.nocs, box, n), key));
    sample.members.push_back(crop_masks_member(source, scene, im_id, gt_index, box, n, "mask"));
    sample.members.push_back(
        crop_masks_member(source, scene, im_id, gt_index, box, n, "mask_visib"));

    SceneCamera camera = scene.cameras.at(im_id);
    camera.K = cropped_intrinsics(camera.K, box, n);
    Json camera_json = image_camera_json(camera, n, n);
    // Where the crop came from: [x0, y0, side] in the frame's continuous pixel coordinates.
    camera_json["crop_box"] = {box.x0, box.y0, box.side};
    camera_json["source_width"] = source.width;
    camera_json["source_height"] = source.height;
    sample.members.push_back(json_member("camera.json", camera_json));
    sample.members.push_back(json_member("gt.json", Json::array({to_json(instance)})));
    // The frame's gt_info (boxes and counts in the frame's pixels, not the crop's).
    sample.members.push_back(json_member("gt_info.json", Json::array({to_json(info)})));
    Json entry = gt9d_entry(instance, source.objects->at(instance.obj_id));
    entry["gt_index"] = gt_index;
    sample.members.push_back(json_member("gt9d.json", Json::array({entry})));
    return sample;
}

}  // namespace

std::vector<std::string> instance_sample_keys(const SceneData& scene, int im_id,
                                              const InstanceCropSettings& settings,
                                              std::map<std::string, long long>* skipped) {
    std::vector<std::string> keys;
    const size_t n = scene.instances(im_id).size();
    for (size_t g = 0; g < n; ++g) {
        const std::string reason = instance_crop_skip_reason(scene.info(im_id, int(g)), settings);
        if (reason.empty())
            keys.push_back(instance_sample_key(scene.name, im_id, int(g)));
        else if (skipped)
            ++(*skipped)[reason_kind(reason)];
    }
    return keys;
}

std::vector<ShardSample> instance_samples(const SampleSource& source, const SceneData& scene,
                                          int im_id, const InstanceCropSettings& settings) {
    std::vector<ShardSample> samples;
    const size_t n = scene.instances(im_id).size();
    std::optional<FrameImages> images;
    for (size_t g = 0; g < n; ++g) {
        if (!instance_crop_skip_reason(scene.info(im_id, int(g)), settings).empty()) continue;
        if (!images) images = read_frame_images(source, scene, im_id);
        samples.push_back(crop_sample(source, scene, im_id, int(g), *images, settings));
    }
    return samples;
}

}  // namespace ov9d
