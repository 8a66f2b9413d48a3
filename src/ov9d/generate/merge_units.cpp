#include "ov9d/generate/merge_units.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "ov9d/core/error.h"
#include "ov9d/generate/dataset_session.h"
#include "ov9d/generate/work_unit.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_images.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/rgb_image.h"

namespace fs = std::filesystem;

namespace ov9d {
namespace {

struct Unit {
    DatasetLayout layout;
    Json identity;  // run.json, "unit" removed
    UnitRecord record;
};

Unit read_unit(const std::string& dir) {
    Unit u;
    u.layout.root = dir;
    u.record = read_unit_record(u.layout);
    const std::string run = (fs::path(u.layout.state_dir()) / "run.json").string();
    u.identity = read_json(run);
    if (!u.identity.is_object() || !u.identity.contains("unit") ||
        u.identity["unit"] != format_unit_spec(u.record.unit))
        throw Error(run, "does not match unit.json's unit " + format_unit_spec(u.record.unit));
    u.identity.erase("unit");
    return u;
}

// The first key whose values differ between two JSON objects, for messages.
std::string first_difference(const Json& a, const Json& b, const std::string& prefix = "") {
    for (const auto& [key, value] : a.items()) {
        if (!b.contains(key)) return prefix + key;
        if (value != b[key])
            return value.is_object() && b[key].is_object()
                       ? first_difference(value, b[key], prefix + key + ".")
                       : prefix + key;
    }
    for (const auto& [key, value] : b.items())
        if (!a.contains(key)) return prefix + key;
    return "";
}

// Same job, same partition, every unit once.
void check_units_agree(const std::vector<Unit>& units) {
    const Unit& first = units.front();
    std::map<int, std::string> seen;
    for (const Unit& u : units) {
        const std::string where = u.layout.root;
        if (u.identity != first.identity)
            throw Error(where, "was made with other settings than " + first.layout.root + " (" +
                                   first_difference(u.identity, first.identity) + " differs)");
        if (u.record.job != first.record.job)
            throw Error(where, "is a unit of another selection than " + first.layout.root + " (" +
                                   first_difference(u.record.job, first.record.job) + " differs)");
        if (u.record.unit.count != first.record.unit.count)
            throw Error(where, "is a unit of " + std::to_string(u.record.unit.count) + ", " +
                                   first.layout.root + " one of " +
                                   std::to_string(first.record.unit.count));
        const auto [it, fresh] = seen.emplace(u.record.unit.index, where);
        if (!fresh)
            throw Error(where,
                        "is unit " + format_unit_spec(u.record.unit) + ", as is " + it->second);
    }
    std::string missing;
    for (int i = 0; i < first.record.unit.count; ++i)
        if (!seen.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (!missing.empty())
        throw Error("", "units " + missing + " of " + std::to_string(first.record.unit.count) +
                            " are not among the folders given");
}

std::string frame_name(const FrameId& f) {
    return f.split + "/" + f.scene + "/" + std::to_string(f.im_id);
}

// Every planned frame rendered in its unit, and planned by one unit only.
void check_frames(const std::vector<Unit>& units) {
    std::map<std::string, std::string> owner;
    for (const Unit& u : units) {
        int missing = 0;
        std::string first_missing;
        for (const FrameId& f : u.record.frames) {
            const auto [it, fresh] = owner.emplace(frame_name(f), u.layout.root);
            if (!fresh)
                throw Error(u.layout.root,
                            "plans frame " + frame_name(f) + ", as does " + it->second);
            if (!frame_done(u.layout, f.split, f.scene, f.im_id) && missing++ == 0)
                first_missing = frame_name(f);
        }
        if (missing > 0)
            throw Error(u.layout.root, "unit " + format_unit_spec(u.record.unit) + ": " +
                                           std::to_string(missing) + " of its " +
                                           std::to_string(u.record.frames.size()) +
                                           " frames are not rendered (first: " + first_missing +
                                           "); run the unit again, then merge");
    }
}

// Puts `from` at `to` whole: a hard link when the file systems allow, else a copy; through a
// temporary and a rename either way, so a killed merge leaves whole files only.
bool place_file(const fs::path& from, const fs::path& to) {
    make_folders(to.parent_path().string());
    const std::string temp = temp_path_for(to.string());
    std::error_code ec;
    fs::create_hard_link(from, temp, ec);
    const bool linked = !ec;
    if (!linked && !fs::copy_file(from, temp, fs::copy_options::overwrite_existing, ec)) {
        discard_temp_file(temp);
        throw Error(to.string(), "cannot copy from " + from.string() + ": " + ec.message());
    }
    commit_temp_file(temp, to.string());
    return linked;
}

// A file more than one unit has (a model, an object record): the same bytes in each.
bool place_shared_file(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    if (fs::exists(to, ec) && read_file(to.string()) == read_file(from.string())) return true;
    return place_file(from, to);
}

// The image files of a frame: <scene>/<folder>/<im_id:06d>.* and <im_id:06d>_<gt>.*.
bool copy_frame(const Unit& u, const DatasetLayout& out, const FrameId& f,
                const std::map<std::string, std::vector<fs::path>>& listing) {
    bool linked = true;
    const std::string stem = bop_image_stem(f.im_id);
    const fs::path scene_dir = u.layout.scene_dir(f.split, f.scene);
    for (const auto& [folder, files] : listing)
        for (const fs::path& file : files) {
            const std::string name = file.filename().string();
            if (name.compare(0, stem.size(), stem) != 0 ||
                (name[stem.size()] != '.' && name[stem.size()] != '_'))
                continue;
            linked = place_file(file, fs::path(out.scene_dir(f.split, f.scene)) / folder / name) &&
                     linked;
        }
    linked = place_file(u.layout.frame_record_path(f.split, f.scene, f.im_id),
                        out.frame_record_path(f.split, f.scene, f.im_id)) &&
             linked;
    return linked;
}

// The image folders of one scene of a unit, listed once.
std::map<std::string, std::vector<fs::path>> list_scene(const fs::path& scene_dir) {
    std::map<std::string, std::vector<fs::path>> listing;
    for (const char* folder : {"rgb", "depth", "nocs", "mask", "mask_visib"}) {
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(scene_dir / folder, ec))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.')
                listing[folder].push_back(e.path());
    }
    return listing;
}

bool copy_unit(const Unit& u, const DatasetLayout& out, MergeReport* report) {
    bool linked = true;
    std::error_code ec;
    for (const char* shared : {"models", ".ov9d/objects"})
        for (const fs::directory_entry& e :
             fs::directory_iterator(fs::path(u.layout.root) / shared, ec))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.')
                linked = place_shared_file(e.path(),
                                           fs::path(out.root) / shared / e.path().filename()) &&
                         linked;
    std::string scene_key;
    std::map<std::string, std::vector<fs::path>> listing;
    for (const FrameId& f : u.record.frames) {
        if (f.split + "/" + f.scene != scene_key) {
            scene_key = f.split + "/" + f.scene;
            listing = list_scene(u.layout.scene_dir(f.split, f.scene));
        }
        linked = copy_frame(u, out, f, listing) && linked;
        ++report->frames;
    }
    return linked;
}

std::vector<std::string> read_class_list(const std::string& path) {
    const Json json = read_json(path);
    std::vector<std::string> names;
    if (!json.is_array()) throw Error(path, "must be a list of category names");
    for (const Json& n : json) {
        if (!n.is_string()) throw Error(path, "must be a list of category names");
        names.push_back(n.get<std::string>());
    }
    return names;
}

// The units' rows in unit order, an object's rows split between units joined again.
std::vector<ContactSheetSource> contact_rows(const std::vector<Unit>& units) {
    std::vector<ContactSheetSource> rows;
    for (const Unit& u : units)
        for (const ContactSheetSource& row : u.record.contact_rows) {
            if (!rows.empty() && rows.back().label == row.label)
                rows.back().frames.insert(rows.back().frames.end(), row.frames.begin(),
                                          row.frames.end());
            else
                rows.push_back(row);
        }
    const Json& job = units.front().record.job;
    if (job.contains("contact_rows") && job["contact_rows"].is_number_integer() &&
        rows.size() > job["contact_rows"].get<size_t>())
        rows.resize(job["contact_rows"].get<size_t>());
    return rows;
}

// The units in unit order, checked to make one job with every frame rendered.
std::vector<Unit> read_checked_units(const std::vector<std::string>& unit_dirs) {
    if (unit_dirs.empty()) throw Error("", "no unit folders given");
    std::vector<Unit> units;
    for (const std::string& dir : unit_dirs) units.push_back(read_unit(dir));
    std::sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) {
        return a.record.unit.index < b.record.unit.index;
    });
    check_units_agree(units);
    check_frames(units);
    return units;
}

}  // namespace

std::vector<std::string> check_units(const std::vector<std::string>& unit_dirs) {
    std::vector<std::string> roots;
    for (const Unit& u : read_checked_units(unit_dirs)) roots.push_back(u.layout.root);
    return roots;
}

MergeReport merge_units(const std::vector<std::string>& unit_dirs, const std::string& out,
                        bool force) {
    for (const std::string& dir : unit_dirs) {
        std::error_code ec;
        if (fs::exists(out, ec) && fs::exists(dir, ec) && fs::equivalent(dir, out, ec))
            throw Error(out, "is one of the units; merge into another folder");
    }
    const std::vector<Unit> units = read_checked_units(unit_dirs);

    DatasetLayout layout;
    layout.root = out;
    const Json& identity = units.front().identity;
    if (identity.contains("recipe") && identity["recipe"].contains("rgb"))
        layout.rgb_ext =
            rgb_extension(parse_rgb_format(identity["recipe"]["rgb"].get<std::string>()));
    DatasetSession session(layout, identity, force);
    MergeReport report;
    report.units = int(units.size());
    std::set<std::pair<std::string, std::string>> scenes;
    for (const Unit& u : units) {
        report.linked = copy_unit(u, layout, &report) && report.linked;
        for (const FrameId& f : u.record.frames) scenes.insert({f.split, f.scene});
    }
    for (const auto& [split, scene] : scenes) session.write_scene(split, scene);
    report.scenes = int(scenes.size());
    const DatasetLayout& first = units.front().layout;
    session.write_root_files(read_camera_json(first.camera_json()),
                             read_class_list(first.class_list_json()));
    std::error_code ec;
    for (const fs::directory_entry& e :
         fs::directory_iterator(fs::path(layout.state_dir()) / "objects", ec))
        report.objects += e.is_regular_file();
    if (units.front().record.contact_per_row > 0)
        session.write_contact_sheet(contact_rows(units), units.front().record.contact_per_row);
    return report;
}

}  // namespace ov9d
