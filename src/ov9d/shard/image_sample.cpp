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

// mask.json / mask_visib.json: {gt_index: RLE}, as bop_imagewise.save_masks writes them.
ShardMember masks_member(const SampleSource& source, const SceneData& scene, int im_id,
                         const char* folder) {
    Json masks = Json::object();
    const size_t n = scene.instances(im_id).size();
    for (size_t g = 0; g < n; ++g) {
        const std::string path =
            source.layout.mask_path(scene.split, scene.name, folder, im_id, int(g));
        const MaskImage mask = read_mask_png(path);
        if (mask.width != source.width || mask.height != source.height)
            throw Error(path, "mask is " + std::to_string(mask.width) + "×" +
                                  std::to_string(mask.height) + ", camera.json says " +
                                  std::to_string(source.width) + "×" +
                                  std::to_string(source.height));
        masks[std::to_string(g)] = to_json(encode_mask_rle(mask));
    }
    return json_member(std::string(folder) + ".json", masks);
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
    const DatasetLayout& layout = source.layout;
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
    sample.members.push_back(masks_member(source, scene, im_id, "mask"));
    sample.members.push_back(masks_member(source, scene, im_id, "mask_visib"));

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
