// One image of a scene: every file it should have exists, decodes and has the camera's size;
// then each instance's masks, scene_gt_info entry, pose and NOCS.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <system_error>

#include "ov9d/check/check_inputs.h"
#include "ov9d/check/instance_checks.h"
#include "ov9d/check/nocs_check.h"
#include "ov9d/check/pixel_set.h"
#include "ov9d/core/error.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/image_file.h"
#include "ov9d/io/nocs_image.h"
#include "ov9d/io/rgb_image.h"

namespace ov9d::check_detail {

namespace {

namespace fs = std::filesystem;

bool is_file(const std::string& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

std::string size_string(int w, int h) {
    return std::to_string(w) + "×" + std::to_string(h);
}

// The size every image of a frame must have: camera.json's, or else the first image's.
struct ExpectedSize {
    int width = 0, height = 0;
    std::string says;  // "camera.json says", "<file> is"
    bool known() const { return width > 0; }
};

// The extent alone: colour images are checked for decoding and size, their pixels are not used.
struct ImageExtent {
    int width = 0, height = 0;
};

// `read` decodes `path`; a missing file, a decoding error and a size other than `expected`
// are findings and give nullopt.
template <typename Read>
auto load(const std::string& path, int im_id, int gt_index, ExpectedSize* expected,
          FindingList* findings, Read read) -> std::optional<decltype(read(path))> {
    if (!is_file(path)) {
        findings->error("files", path, im_id, gt_index, "missing");
        return std::nullopt;
    }
    std::optional<decltype(read(path))> image;
    try {
        image = read(path);
    } catch (const Error& e) {
        findings->error("decode", path, im_id, gt_index, e.reason());
        return std::nullopt;
    } catch (const std::exception& e) {
        findings->error("decode", path, im_id, gt_index, e.what());
        return std::nullopt;
    }
    if (!expected->known()) {
        *expected = {image->width, image->height, path + " is"};
    } else if (image->width != expected->width || image->height != expected->height) {
        findings->error("image_size", path, im_id, gt_index,
                        "is " + size_string(image->width, image->height) + ", " + expected->says +
                            " " + size_string(expected->width, expected->height));
        return std::nullopt;
    }
    return image;
}

template <typename T>
ImageExtent extent(const Image<T>& image) {
    return {image.width, image.height};
}

// gray/: 8-bit, or 16-bit as some industrial sensors give.
ImageExtent read_gray_extent(const std::string& path, const char* format) {
    try {
        return extent(read_image_file<std::uint8_t>(path, format, 1, "gray image"));
    } catch (const Error&) {
        return extent(read_image_file<std::uint16_t>(path, format, 1, "gray image"));
    }
}

ImageExtent read_color_extent(const std::string& path, bool gray) {
    const std::string ext = fs::path(path).extension().string();
    const char* format = ext == ".tif" ? "tiff" : ext == ".png" ? "png" : "jpeg";
    if (gray) return read_gray_extent(path, format);
    if (ext == ".tif") return extent(read_image_file<std::uint8_t>(path, "tiff", 3, "RGB TIFF"));
    return extent(read_rgb_image(path));
}

// The first existing image of `folder` with each extension, else the first (reported missing).
std::string find_with_extension(const SceneData& scene, const std::string& folder, int im_id,
                                std::initializer_list<const char*> extensions) {
    for (const char* ext : extensions) {
        const std::string path =
            scene.layout.image_path(scene.split, scene.name, folder.c_str(), im_id, ext);
        if (is_file(path)) return path;
    }
    return scene.layout.image_path(scene.split, scene.name, folder.c_str(), im_id,
                                   *extensions.begin());
}

std::string nocs_message(const NocsComparison& c) {
    char line[160];
    std::string out = "differs from the NOCS of the back-projected depth at " +
                      std::to_string(c.bad) + " of " + std::to_string(c.compared) + " pixels";
    for (size_t k = 0; k < c.worst.size(); ++k) {
        const NocsPixelError& e = c.worst[k];
        if (k == 0)
            std::snprintf(line, sizeof line, ": worst %.5f at (%d, %d) (tolerance %.5f)", e.error,
                          e.x, e.y, e.tolerance);
        else
            std::snprintf(line, sizeof line, ", %.5f at (%d, %d)", e.error, e.x, e.y);
        out += line;
    }
    return out;
}

// Pixels with a NOCS value where no instance's mask_visib is set.
void check_nocs_background(const NocsPngImage& nocs,
                           const std::vector<std::optional<MaskImage>>& visib,
                           const std::string& nocs_path, int im_id, FindingList* findings) {
    const PixelSet stray = pixel_set(nocs.width, nocs.height, [&](int x, int y) {
        if (!(nocs.at(x, y, 0) | nocs.at(x, y, 1) | nocs.at(x, y, 2))) return false;
        for (const std::optional<MaskImage>& m : visib)
            if (m->at(x, y)) return false;
        return true;
    });
    if (stray.count)
        findings->error("nocs_background", nocs_path, im_id, -1,
                        std::to_string(stray.count) +
                            " pixels have a NOCS value but no instance's mask_visib (first at " +
                            stray.first() + ")");
}

}  // namespace

void check_image(const DatasetData& dataset, const SceneData& scene, int im_id,
                 FindingList* findings, ImageStats* stats) {
    ExpectedSize expected;
    if (dataset.camera)
        expected = {dataset.camera->width, dataset.camera->height, "camera.json says"};

    std::optional<DepthImage> depth;
    std::string depth_path;
    if (scene.has_depth) {
        depth_path = find_with_extension(scene, "depth", im_id, {".png", ".tif"});
        depth = load(depth_path, im_id, -1, &expected, findings, [](const std::string& p) {
            if (fs::path(p).extension() == ".tif")
                return read_image_file<std::uint16_t>(p, "tiff", 1, "depth TIFF");
            return read_depth_png(p);
        });
    }
    if (depth) {
        const PixelSet saturated = pixel_set(
            depth->width, depth->height, [&](int x, int y) { return depth->at(x, y) == 65535; });
        if (saturated.count)
            findings->warning("depth", depth_path, im_id, -1,
                              std::to_string(saturated.count) +
                                  " pixels hold 65535, the largest uint16: depth clamped? (first "
                                  "at " +
                                  saturated.first() + ")");
    }
    if (!scene.color_folder.empty()) {
        const bool gray = scene.color_folder == "gray";
        const std::string path = find_with_extension(scene, scene.color_folder, im_id,
                                                     {".png", ".jpg", ".jpeg", ".tif"});
        load(path, im_id, -1, &expected, findings,
             [gray](const std::string& p) { return read_color_extent(p, gray); });
    }
    std::optional<NocsPngImage> nocs;
    const std::string nocs_path = scene.layout.nocs_path(scene.split, scene.name, im_id);
    if (scene.has_nocs) nocs = load(nocs_path, im_id, -1, &expected, findings, read_nocs_png);

    const auto gt_entry = scene.gt.find(im_id);
    if (gt_entry == scene.gt.end() || !gt_entry->second) return;
    const GtEntries& instances = *gt_entry->second;
    const GtInfoEntries* infos = nullptr;
    if (const auto it = scene.gt_info.find(im_id); it != scene.gt_info.end() && it->second)
        infos = &*it->second;
    const SceneCamera* camera = nullptr;
    if (const auto it = scene.cameras.find(im_id); it != scene.cameras.end() && it->second)
        camera = &*it->second;
    const std::string gt_path = scene.file("scene_gt.json");
    const std::string info_path = scene.file("scene_gt_info.json");

    const int n = int(instances.size());
    std::vector<std::optional<MaskImage>> masks(n), visibs(n);
    bool every_visib = scene.has_mask_visib;
    for (int g = 0; g < n; ++g) {
        InstanceImages images;
        images.mask_path = scene.layout.mask_path(scene.split, scene.name, "mask", im_id, g);
        images.mask_visib_path =
            scene.layout.mask_path(scene.split, scene.name, "mask_visib", im_id, g);
        images.depth_path = depth_path;
        if (scene.has_mask)
            masks[g] = load(images.mask_path, im_id, g, &expected, findings, read_mask_png);
        if (scene.has_mask_visib)
            visibs[g] = load(images.mask_visib_path, im_id, g, &expected, findings, read_mask_png);
        every_visib = every_visib && visibs[g].has_value();
        images.mask = masks[g] ? &*masks[g] : nullptr;
        images.mask_visib = visibs[g] ? &*visibs[g] : nullptr;
        images.depth = depth ? &*depth : nullptr;

        check_masks(images, dataset.options.allow_depth_holes, im_id, g, findings);
        if (infos && g < int(infos->size()) && (*infos)[size_t(g)])
            check_gt_info(*(*infos)[size_t(g)], info_path, images, im_id, g, findings);

        if (!instances[size_t(g)]) continue;
        const SceneGtInstance& gt = *instances[size_t(g)];
        if (!check_pose(gt, gt_path, im_id, g, findings)) continue;
        const auto model = dataset.models_info.find(gt.obj_id);
        if (!nocs || !depth || !images.mask_visib || !camera ||
            model == dataset.models_info.end() || !(model->second.diagonal_mm() > 0))
            continue;
        const NocsComparison c =
            compare_nocs_with_depth(*nocs, *depth, *images.mask_visib, camera->K,
                                    camera->depth_scale, gt.cam_from_model, model->second);
        stats->nocs_pixels += c.compared;
        if (c.bad) findings->error("nocs", nocs_path, im_id, g, nocs_message(c));
    }
    stats->instances += n;
    if (nocs && every_visib) check_nocs_background(*nocs, visibs, nocs_path, im_id, findings);
}

}  // namespace ov9d::check_detail
