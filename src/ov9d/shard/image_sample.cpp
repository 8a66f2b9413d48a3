#include "ov9d/shard/image_sample.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/shard/mask_rle.h"
#include "ov9d/shard/sample_key.h"

namespace ov9d {
namespace {

// mask.json and mask_visib.json: {gt_index: RLE}, as bop_imagewise.save_masks writes them. An
// instance nothing occludes has a mask_visib file identical to its mask: decoded once.
std::pair<ShardMember, ShardMember> masks_members(const SampleSource& source,
                                                  const SceneData& scene, int im_id) {
    Json masks = Json::object(), masks_visib = Json::object();
    const size_t n = scene.instances(im_id).size();
    auto rle_of = [&](const std::string& bytes, const std::string& path) {
        const MaskImage mask = decode_mask_png(bytes, path);
        if (mask.width != source.width || mask.height != source.height)
            throw Error(path, "mask is " + std::to_string(mask.width) + "×" +
                                  std::to_string(mask.height) + ", camera.json says " +
                                  std::to_string(source.width) + "×" +
                                  std::to_string(source.height));
        return to_json(encode_mask_rle(mask));
    };
    for (size_t g = 0; g < n; ++g) {
        const std::string key = std::to_string(g);
        const DatasetLayout& layout = scene.layout(im_id);
        const std::string path = layout.mask_path(scene.split, scene.name, "mask", im_id, int(g));
        const std::string visib_path =
            layout.mask_path(scene.split, scene.name, "mask_visib", im_id, int(g));
        const std::string bytes = read_file(path), visib_bytes = read_file(visib_path);
        masks[key] = rle_of(bytes, path);
        masks_visib[key] = visib_bytes == bytes ? masks[key] : rle_of(visib_bytes, visib_path);
    }
    return {json_member("mask.json", masks), json_member("mask_visib.json", masks_visib)};
}

}  // namespace

ShardMember json_member(const std::string& suffix, const Json& value) {
    return {suffix, dump_bop_json(value)};
}

Json image_camera_json(const SceneCamera& camera, int width, int height) {
    Json json = to_json(camera);
    json["width"] = width;
    json["height"] = height;
    return json;
}

Json gt9d_entry(const SceneGtInstance& instance, const ShardObject& object) {
    const ObjectInfo& info = object.info;
    // The 9D pose is the bounding box's: its centre is the model origin in ov9d's datasets,
    // not necessarily in another tool's.
    const Vec3 centre_model = info.bbox_min_mm + 0.5 * info.bbox_size_mm;
    const Vec3 t = instance.cam_from_model * centre_model;
    Json entry = {{"obj_id", instance.obj_id},
                  {"name", info.name},
                  {"category", info.category},
                  {"class_id", object.class_id},
                  {"R", to_json_array(instance.cam_from_model.R)},
                  {"t", to_json_array(t)},
                  {"size", to_json_array(info.bbox_size_mm)},
                  {"symmetry_class", symmetry_class_name(info.symmetry_class())}};
    symmetries_to_json(info, &entry);
    return entry;
}

ShardSample image_sample(const SampleSource& source, const SceneData& scene, int im_id) {
    ShardSample sample;
    sample.key = image_sample_key(scene.name, im_id);
    const DatasetLayout& layout = scene.layout(im_id);
    const std::string rgb = find_rgb_path(layout, scene.split, scene.name, im_id);
    if (rgb.empty())
        throw Error(layout.rgb_path(scene.split, scene.name, im_id),
                    "missing (no .png, .jpg or .jpeg)");
    std::string ext = std::filesystem::path(rgb).extension().string();
    sample.members.push_back({"rgb" + ext, read_file(rgb)});
    sample.members.push_back(
        {"depth.png", read_file(layout.depth_path(scene.split, scene.name, im_id))});
    const std::string nocs = layout.nocs_path(scene.split, scene.name, im_id);
    std::error_code ec;
    if (std::filesystem::is_regular_file(nocs, ec))
        sample.members.push_back({"nocs.png", read_file(nocs)});
    auto [masks, masks_visib] = masks_members(source, scene, im_id);
    sample.members.push_back(std::move(masks));
    sample.members.push_back(std::move(masks_visib));

    const std::vector<SceneGtInstance>& instances = scene.instances(im_id);
    sample.members.push_back(json_member(
        "camera.json", image_camera_json(scene.cameras.at(im_id), source.width, source.height)));
    Json gt = Json::array(), gt_info = Json::array(), gt9d = Json::array();
    for (size_t g = 0; g < instances.size(); ++g) {
        gt.push_back(to_json(instances[g]));
        gt_info.push_back(to_json(scene.info(im_id, int(g))));
        gt9d.push_back(gt9d_entry(instances[g], source.objects->at(instances[g].obj_id)));
    }
    sample.members.push_back(json_member("gt.json", gt));
    sample.members.push_back(json_member("gt_info.json", gt_info));
    sample.members.push_back(json_member("gt9d.json", gt9d));
    return sample;
}

}  // namespace ov9d
