#include "ov9d/generate/dataset_session.h"

#include <filesystem>
#include <set>
#include <system_error>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/contact_sheet.h"
#include "ov9d/mesh/bop_ply.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

std::string differing_keys(const Json& a, const Json& b) {
    std::string keys;
    std::set<std::string> all;
    for (const auto& item : a.items()) all.insert(item.key());
    for (const auto& item : b.items()) all.insert(item.key());
    for (const std::string& k : all)
        if (!a.contains(k) || !b.contains(k) || a[k] != b[k])
            keys += (keys.empty() ? "" : ", ") + k;
    return keys;
}

void remove_tree(const fs::path& path) {
    std::error_code ec;
    fs::remove_all(path, ec);
    if (ec) throw Error(path.string(), "cannot remove: " + ec.message());
}

// True if `root` holds nothing but our bookkeeping folder: a run killed before it recorded its
// identity (nothing was rendered yet).
bool only_bookkeeping(const fs::path& root) {
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(root, ec))
        if (entry.path().filename() != ".ov9d") return false;
    return !ec;
}

std::string command_of(const Json& identity) {
    return identity.is_object() && identity.contains("command") && identity["command"].is_string()
               ? identity["command"].get<std::string>()
               : "ov9d";
}

// What a refusal says of the run that made the folder.
std::string made_by(const Json& previous, const Json& identity) {
    if (command_of(previous) != command_of(identity)) return "`" + command_of(previous) + "`";
    if (previous.contains("recipe") && previous["recipe"].is_object() &&
        identity.contains("recipe") && identity["recipe"].is_object())
        return "a recipe that differs in: " +
               differing_keys(previous["recipe"], identity["recipe"]);
    return "other settings (" + differing_keys(previous, identity) + ")";
}

// Throws when the folder may not be claimed; returns true when it was claimed with another
// identity and forced, so its records must go.
bool check_claim(const DatasetLayout& layout, const Json& identity, bool force) {
    const fs::path root = layout.root;
    const fs::path run_path = fs::path(layout.state_dir()) / "run.json";
    std::error_code ec;
    if (!fs::exists(root, ec)) return false;
    if (!fs::is_directory(root, ec)) throw Error(root.string(), "exists and is not a folder");
    if (fs::exists(run_path, ec)) {
        const Json previous = read_json(run_path.string());
        if (previous == identity) return false;
        if (!force)
            throw Error(root.string(), "was rendered with " + made_by(previous, identity) +
                                           "; choose another --out, or pass --force to render "
                                           "every frame again");
        return true;
    }
    if (!only_bookkeeping(root) && !force)
        throw Error(root.string(), "is not empty and is not an ov9d " + command_of(identity) +
                                       " output; choose another --out or pass --force");
    return false;
}

}  // namespace

void DatasetSession::check(const DatasetLayout& layout, const Json& identity, bool force) {
    check_claim(layout, identity, force);
}

DatasetSession::DatasetSession(DatasetLayout layout, Json identity, bool force)
    : layout_(std::move(layout)), force_(force) {
    const fs::path state = layout_.state_dir();
    if (check_claim(layout_, identity, force_)) {
        remove_tree(state / "frames");
        remove_tree(state / "objects");
    }
    make_folders(state.string());
    write_file_atomic((state / "run.json").string(), dump_python_json(identity) + "\n");
    remove_stale_temporaries(layout_.root);
}

Json DatasetSession::recorded_object(int obj_id) const {
    return read_object_record(layout_, obj_id);
}

void DatasetSession::register_object(const Model& model, const Json& objects_entry,
                                     const std::string& split,
                                     const std::vector<std::string>& scenes) {
    const int obj_id = model.info.obj_id;
    const Json previous = read_object_record(layout_, obj_id);
    if (!previous.is_null() && previous != objects_entry) {
        if (!force_)
            throw Error(layout_.object_record_path(obj_id),
                        "object " + std::to_string(obj_id) + " was rendered as " + previous.dump() +
                            ", now it is " + objects_entry.dump() +
                            "; choose another --out or pass --force");
        for (const std::string& s : scenes)
            remove_tree(fs::path(layout_.state_dir()) / "frames" / split / s);
    }
    make_folders(layout_.models_dir());
    write_bop_ply(model, layout_.model_path(obj_id));
    write_object_record(layout_, model.info, objects_entry);
}

bool DatasetSession::frame_done(const FrameId& frame) const {
    return ov9d::frame_done(layout_, frame.split, frame.scene, frame.im_id);
}

double DatasetSession::write_frame(const FrameId& frame, const FrameImages& images,
                                   const Camera& camera, double preferred_depth_scale,
                                   const std::vector<FrameInstance>& instances) const {
    if (instances.size() != images.objects.size())
        throw Error(layout_.scene_dir(frame.split, frame.scene),
                    "frame " + std::to_string(frame.im_id) + ": " +
                        std::to_string(instances.size()) + " instances for " +
                        std::to_string(images.objects.size()) + " rendered objects");
    std::error_code ec;
    fs::remove(layout_.frame_record_path(frame.split, frame.scene, frame.im_id), ec);
    const double depth_scale = depth_scale_to_fit(images.depth_mm, preferred_depth_scale);
    const DepthImage depth =
        depth_mm_to_png(images.depth_mm, images.width, images.height, depth_scale);
    FrameRecord record;
    record.camera.K = camera.K;
    record.camera.depth_scale = depth_scale;
    record.camera.cam_from_world = camera.cam_from_world;
    for (size_t g = 0; g < instances.size(); ++g) {
        SceneGtInstance gt;
        gt.obj_id = instances[g].info->obj_id;
        gt.cam_from_model = instances[g].cam_from_model;
        record.gt.push_back(gt);
        record.gt_info.push_back(images.objects[g].gt_info);
        record.meta.push_back(scene_meta_instance(*instances[g].info));
    }
    ov9d::write_frame(layout_, frame.split, frame.scene, frame.im_id,
                      frame_image_files(images, depth), record);
    return depth_scale;
}

void DatasetSession::write_scene(const std::string& split, const std::string& scene) const {
    write_scene_files(layout_, split, scene);
}

bool DatasetSession::scene_written(const std::string& split, const std::string& scene) const {
    std::error_code ec;
    return fs::exists(layout_.scene_file(split, scene, "scene_gt.json"), ec);
}

void DatasetSession::write_root_files(const CameraJson& camera,
                                      const std::vector<std::string>& class_list) const {
    write_dataset_root_files(layout_, camera, class_list);
}

std::string DatasetSession::write_contact_sheet(const std::vector<ContactSheetSource>& sources,
                                                int per_row) const {
    std::vector<ContactSheetRow> rows;
    constexpr size_t kMaxRows = 40;
    for (const ContactSheetSource& source : sources) {
        if (rows.size() == kMaxRows) break;
        ContactSheetRow row;
        row.label = source.label;
        for (const FrameId& frame : source.frames) {
            if (int(row.thumbnails.size()) == per_row) break;
            if (!frame_done(frame)) continue;
            const std::string path = layout_.rgb_path(frame.split, frame.scene, frame.im_id);
            row.thumbnails.push_back(downscale_rgb(read_rgb_image(path), 128));
        }
        if (!row.thumbnails.empty()) rows.push_back(std::move(row));
    }
    if (rows.empty()) return "";
    const std::string path = layout_.contact_sheet_png();
    write_contact_sheet_png(path, rows, 128);
    return path;
}

FrameImageFiles frame_image_files(const FrameImages& images, const DepthImage& depth) {
    FrameImageFiles files;
    files.rgb = &images.rgb8;
    files.depth = &depth;
    files.nocs = &images.nocs;
    for (const ObjectImages& object : images.objects) {
        files.masks.push_back(&object.mask);
        files.masks_visib.push_back(&object.mask_visib);
    }
    return files;
}

}  // namespace ov9d
