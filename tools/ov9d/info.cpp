// `ov9d info PATH`: what a mesh, an object set or a dataset holds.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "ov9d/core/error.h"
#include "ov9d/core/progress.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/dataset.h"
#include "ov9d/mesh/object_set.h"
#include "ov9d/mesh/object_summary.h"

namespace ov9d::cli {
namespace {

namespace fs = std::filesystem;

struct InfoOptions {
    std::string path;
    bool json = false;
    std::string unit;  // empty = not given
};

Json vec_json(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

// Declared: what the file says (null where it says nothing); the rest: what was used.
Json unit_json(const UnitChoice& u) {
    const bool declared = u.declared.mm_per_unit > 0;
    return {{"mm_per_unit", u.mm_per_unit},
            {"description", u.description()},
            {"declared_mm_per_unit", declared ? Json(u.declared.mm_per_unit) : Json(nullptr)},
            {"declared", u.declared.source}};
}

Json summary_json(const ObjectSummary& s) {
    return {{"name", s.name},
            {"category", s.category},
            {"mesh", s.mesh},
            {"vertices", s.vertices},
            {"triangles", s.triangles},
            {"textured", s.textured},
            {"bbox_min_mm", vec_json(s.bbox_min_mm)},
            {"bbox_size_mm", vec_json(s.bbox_size_mm)},
            {"diameter_mm", s.diameter_mm},
            {"unit", unit_json(s.unit)}};
}

void print_object_table(const std::vector<ObjectSummary>& objects) {
    std::printf("%-24s %-16s %10s %10s %8s %26s %12s  %s\n", "name", "category", "vertices",
                "triangles", "textured", "size x×y×z (mm)", "diameter", "unit");
    for (const ObjectSummary& s : objects) {
        char size[64];
        std::snprintf(size, sizeof size, "%.1f × %.1f × %.1f", s.bbox_size_mm.x(),
                      s.bbox_size_mm.y(), s.bbox_size_mm.z());
        std::printf("%-24s %-16s %10zu %10zu %8s %26s %12.1f  %s\n", s.name.c_str(),
                    s.category.c_str(), s.vertices, s.triangles, s.textured ? "yes" : "no", size,
                    s.diameter_mm, s.unit.description().c_str());
    }
}

// --unit as a request ("" = not given).
UnitRequest unit_option(const std::string& unit) {
    if (unit.empty()) return {};
    return {unit_scale_to_mm(unit), "--unit " + unit};
}

// Objects of a mesh file, manifest or tree; errors of single objects are reported and counted.
int info_objects(const InfoOptions& opt) {
    UnitRequest unit = unit_option(opt.unit);
    ObjectSet set;
    if (fs::is_regular_file(opt.path) && is_mesh_file(opt.path)) {
        ObjectEntry entry;
        entry.name = fs::path(opt.path).stem().string();
        entry.mesh = opt.path;
        entry.mesh_path = opt.path;
        entry.scale_to_mm = unit.mm_per_unit;
        entry.scale_source = unit.source;
        set.source = opt.path;
        set.objects.push_back(entry);
    } else {
        set = open_object_set(opt.path, unit);
    }

    std::vector<ObjectSummary> summaries;
    int failures = 0;
    // Progress only for sets: one mesh answers at once.
    std::optional<Progress> progress;
    if (set.objects.size() > 1) progress.emplace("info", set.objects.size(), "objects");
    for (const ObjectEntry& entry : set.objects) {
        try {
            summaries.push_back(summarize_object(entry));
        } catch (const Error& e) {
            std::fprintf(stderr, "error: %s\n", e.what());
            ++failures;
        }
        if (progress) progress->advance();
    }
    if (progress) progress->finish();

    if (opt.json) {
        Json objects = Json::array();
        for (const ObjectSummary& s : summaries) objects.push_back(summary_json(s));
        std::printf("%s\n", Json{{"objects", objects}}.dump(2).c_str());
    } else {
        print_object_table(summaries);
        if (failures)
            std::printf("%d of %zu objects failed to load\n", failures, set.objects.size());
    }
    return failures ? 1 : 0;
}

int info_dataset(const InfoOptions& opt) {
    DatasetSummary ds = scan_dataset(opt.path);
    ModelsInfo models;
    const std::string models_info_path =
        (fs::path(opt.path) / "models" / "models_info.json").string();
    if (fs::exists(models_info_path)) models = read_models_info(models_info_path);
    Json names = Json::object();
    const std::string objects_path = (fs::path(opt.path) / "objects.json").string();
    if (fs::exists(objects_path)) names = read_json(objects_path);

    Json objects = Json::array();
    for (const auto& [obj_id, info] : models) {
        Json o = {{"obj_id", obj_id},
                  {"bbox_min_mm", vec_json(info.bbox_min_mm)},
                  {"bbox_size_mm", vec_json(info.bbox_size_mm)},
                  {"diameter_mm", info.diameter_mm},
                  {"symmetry", symmetry_class_name(info.symmetry_class())}};
        const std::string key = std::to_string(obj_id);
        if (names.is_object() && names.contains(key) && names[key].is_object()) {
            for (const char* field : {"name", "category"})
                if (names[key].contains(field)) o[field] = names[key][field];
        }
        objects.push_back(o);
    }
    Json scenes = Json::array();
    for (const SceneDir& s : ds.scenes)
        scenes.push_back({{"split", s.split},
                          {"scene", s.name},
                          {"images", s.images},
                          {"instances", s.instances}});

    if (opt.json) {
        Json out = {{"dataset", opt.path},
                    {"scenes", scenes},
                    {"images", ds.images},
                    {"instances", ds.instances},
                    {"objects", objects}};
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("dataset %s: %zu scenes, %d images, %d instances, %zu objects\n", opt.path.c_str(),
                ds.scenes.size(), ds.images, ds.instances, models.size());
    for (const SceneDir& s : ds.scenes)
        std::printf("  %s%s%s: %d images, %d instances\n", s.split.c_str(),
                    s.split.empty() ? "" : "/", s.name.c_str(), s.images, s.instances);
    for (const Json& o : objects)
        std::printf("  obj %d %s: %.1f × %.1f × %.1f mm, diameter %.1f mm, symmetry %s\n",
                    o["obj_id"].get<int>(), o.value("name", std::string()).c_str(),
                    o["bbox_size_mm"][0].get<double>(), o["bbox_size_mm"][1].get<double>(),
                    o["bbox_size_mm"][2].get<double>(), o["diameter_mm"].get<double>(),
                    o["symmetry"].get<std::string>().c_str());
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<InfoOptions>();
    CLI::App* cmd = app.add_subcommand(
        "info",
        "Describe a mesh, an object set (objectset.json or an OmniObject3D-style tree) or a BOP "
        "dataset.\n\n"
        "Examples:\n"
        "  ov9d info --unit m tests/data/meshes/fuze.obj\n"
        "  ov9d info examples/objects/objectset.json\n"
        "  ov9d info --unit mm raw_scans/              "
        "(raw_scans/<category>/<object>/Scan/Scan.obj)\n"
        "  ov9d info --json out/oo3d9d_single          (a dataset: scenes, images, objects)");
    cmd->add_option("path", opt->path, "mesh file, objectset.json, object tree or dataset")
        ->required();
    cmd->add_flag("--json", opt->json, "print JSON instead of a table");
    cmd->add_option("--unit", opt->unit,
                    "unit of a bare mesh or tree; overrides the unit a file declares (glTF, "
                    "COLLADA, FBX, AMF), with a warning where they differ (default: the file's "
                    "unit, else mm)")
        ->check(CLI::IsMember({"mm", "cm", "m"}));
    cmd->callback([opt, action] {
        *action = [opt] {
            if (!fs::exists(opt->path)) throw Error(opt->path, "no such file or directory");
            if (fs::is_directory(opt->path) && is_bop_dataset(opt->path)) return info_dataset(*opt);
            return info_objects(*opt);
        };
    });
}

ObjectSet open_set_option(const std::string& path, const std::string& unit) {
    return open_object_set(path, unit_option(unit));
}

}  // namespace ov9d::cli
