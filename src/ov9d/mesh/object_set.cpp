#include "ov9d/mesh/object_set.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>
#include <tuple>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/mesh/importers.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::string in_quotes(const std::string& s) {
    return "'" + s + "'";
}

// Names become file and folder names downstream, so they stay plain.
bool plain_name(const std::string& name) {
    if (name.empty() || name == "." || name == "..") return false;
    for (unsigned char c : name)
        if (c == '/' || c == '\\' || c < 0x20 || c == 0x7f) return false;
    return true;
}

// Whether `inner` is `outer` or below it, both already canonical.
bool inside(const fs::path& inner, const fs::path& outer) {
    const fs::path rel = inner.lexically_relative(outer);
    if (rel.empty()) return false;
    const std::string first = rel.begin()->string();
    return first != ".." && !rel.is_absolute();
}

bool loadable_mesh_file(const fs::path& path) {
    return is_mesh_file(path.string()) || assimp_reads_extension(lower(path.extension().string()));
}

void check_scale(double scale_to_mm, const std::string& source) {
    if (!std::isfinite(scale_to_mm) || !(scale_to_mm > 0))
        throw Error(source, "scale to millimetres must be a positive number, not " +
                                std::to_string(scale_to_mm));
}

// A non-empty string (absent: "", unless required).
std::string plain_string(JsonReader& f, const char* key, bool required) {
    if (!required && !f.has(key)) return "";
    const std::string value = f.string(key);
    if (value.empty()) f.fail(key, "is empty");
    return value;
}

ObjectEntry read_entry(JsonReader& f, const fs::path& root) {
    f.expect_object();
    ObjectEntry entry;
    entry.name = plain_string(f, "name", true);
    f.set_context("object " + in_quotes(entry.name));
    if (!plain_name(entry.name))
        f.fail("name", in_quotes(entry.name) + " must not hold '/', '\\' or control characters");
    entry.category = plain_string(f, "category", false);
    if (entry.category.empty()) entry.category = category_of_object_name(entry.name);
    if (!plain_name(entry.category))
        f.fail("category",
               in_quotes(entry.category) + " must not hold '/', '\\' or control characters");

    const bool has_unit = f.has("unit"), has_scale = f.has("scale_to_mm");
    if (has_unit && has_scale) f.fail("give \"unit\" or \"scale_to_mm\", not both");
    if (has_unit) {
        const std::string unit = plain_string(f, "unit", true);
        try {
            entry.scale_to_mm = unit_scale_to_mm(unit);
            entry.scale_source = "manifest unit";
        } catch (const Error& e) {
            f.fail("unit", e.reason());
        }
    } else if (has_scale) {
        const double scale = f.number("scale_to_mm");
        if (!(scale > 0))
            f.fail("scale_to_mm", "must be a positive number, not " + python_float_repr(scale));
        entry.scale_to_mm = scale;
        entry.scale_source = "manifest scale_to_mm";
    }

    entry.mesh = plain_string(f, "mesh", true);
    const fs::path given(entry.mesh);
    if (given.is_absolute())
        f.fail("mesh", in_quotes(entry.mesh) +
                           " is absolute; it must be relative to the manifest's folder");
    std::error_code ec;
    // weakly_canonical resolves symlinks too, so a link pointing out of the folder is caught.
    const fs::path resolved = fs::weakly_canonical(root / given, ec);
    if (ec || !inside(resolved, root))
        f.fail("mesh", in_quotes(entry.mesh) + " leaves the manifest's folder " + root.string());
    if (!fs::exists(resolved, ec))
        f.fail("mesh", in_quotes(entry.mesh) + " not found (looked for " + resolved.string() + ")");
    if (!fs::is_regular_file(resolved, ec))
        f.fail("mesh", in_quotes(entry.mesh) + " is not a file");
    if (!loadable_mesh_file(resolved))
        f.fail("mesh", in_quotes(entry.mesh) + " is not in a format ov9d reads");
    entry.mesh_path = resolved.string();
    return entry;
}

// Discovery's choice among the mesh files of one object folder, best first.
auto mesh_rank(const fs::path& relative) {
    static const std::map<std::string, int> priority = {
        {".obj", 1}, {".glb", 2}, {".gltf", 3}, {".ply", 4}};
    const std::string generic = relative.generic_string();
    const bool scan =
        generic == "Scan/Scan.obj" ||
        (generic.size() > 14 && generic.compare(generic.size() - 14, 14, "/Scan/Scan.obj") == 0);
    auto it = priority.find(lower(relative.extension().string()));
    const int ext = it == priority.end() ? 5 : it->second;
    return std::make_tuple(scan ? 0 : 1, ext, generic.size(), generic);
}

std::vector<fs::path> sorted_subfolders(const fs::path& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!name.empty() && name[0] != '.' && e.is_directory(ec)) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

double unit_scale_to_mm(const std::string& unit) {
    if (unit == "mm") return 1.0;
    if (unit == "cm") return 10.0;
    if (unit == "m") return 1000.0;
    throw Error("", "unknown unit " + in_quotes(unit) + " (expected mm, cm or m)");
}

std::string category_of_object_name(const std::string& name) {
    const std::size_t cut = name.rfind('_');
    if (cut == std::string::npos || cut == 0 || cut + 1 == name.size()) return name;
    for (std::size_t i = cut + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return name;
    return name.substr(0, cut);
}

bool is_mesh_file(const std::string& path) {
    static const std::set<std::string> extensions = {
        ".obj", ".glb", ".gltf", ".ply", ".stl", ".off",  ".dae", ".fbx", ".3ds",
        ".x",   ".lwo", ".ase",  ".3mf", ".ac",  ".ms3d", ".x3d", ".amf", ".blend"};
    return extensions.count(lower(fs::path(path).extension().string())) > 0;
}

ObjectSet read_object_set_manifest(const std::string& manifest_path) {
    const Json doc = read_json(manifest_path);
    JsonReader reader(doc, manifest_path);
    if (!doc.is_object())
        throw Error(manifest_path,
                    "expected an object with \"objects\", found " + describe_json_type(doc));
    const Json* objects = reader.get("objects");
    if (!objects) {
        const std::string typo = reader.misspelling_of("objects");
        throw Error(
            manifest_path,
            "missing \"objects\"" + (typo.empty() ? "" : " (is '" + typo + "' meant to be it?)"));
    }
    if (!objects->is_array())
        throw Error(manifest_path,
                    "\"objects\" must be an array, not " + describe_json_type(*objects));
    if (objects->empty()) throw Error(manifest_path, "\"objects\" is empty");

    std::error_code ec;
    fs::path dir = fs::path(manifest_path).parent_path();
    if (dir.empty()) dir = ".";
    const fs::path root = fs::weakly_canonical(fs::absolute(dir, ec), ec);
    if (ec) throw Error(manifest_path, "cannot resolve its folder: " + ec.message());

    ObjectSet set;
    set.source = manifest_path;
    std::map<std::string, std::size_t> seen;
    std::vector<JsonReader> entries = reader.elements("objects");
    for (std::size_t i = 0; i < entries.size(); ++i) {
        ObjectEntry entry = read_entry(entries[i], root);
        auto [it, inserted] = seen.emplace(entry.name, i);
        if (!inserted)
            throw Error(manifest_path, "objects[" + std::to_string(i) + "]: duplicate name " +
                                           in_quotes(entry.name) + " (first used by objects[" +
                                           std::to_string(it->second) + "])");
        set.objects.push_back(std::move(entry));
    }
    reader.finish();
    return set;
}

ObjectSet discover_object_tree(const std::string& root, const UnitRequest& unit) {
    if (unit.mm_per_unit) check_scale(*unit.mm_per_unit, root);
    std::error_code ec;
    if (!fs::is_directory(root, ec)) throw Error(root, "not a folder");

    ObjectSet set;
    set.source = root;
    for (const fs::path& category : sorted_subfolders(root)) {
        for (const fs::path& object : sorted_subfolders(category)) {
            std::vector<fs::path> meshes;
            const auto options = fs::directory_options::skip_permission_denied;
            for (fs::recursive_directory_iterator it(object, options, ec), end; !ec && it != end;
                 it.increment(ec)) {
                const std::string name = it->path().filename().string();
                if (!name.empty() && name[0] == '.') {
                    if (it->is_directory(ec)) it.disable_recursion_pending();
                    continue;
                }
                if (it->is_regular_file(ec) && is_mesh_file(it->path().string()))
                    meshes.push_back(it->path().lexically_relative(object));
            }
            if (ec) throw Error(object.string(), "cannot list: " + ec.message());
            if (meshes.empty()) {
                warn(object.string(), "no mesh file in this object folder; skipped");
                continue;
            }
            const fs::path best = *std::min_element(
                meshes.begin(), meshes.end(),
                [](const fs::path& a, const fs::path& b) { return mesh_rank(a) < mesh_rank(b); });
            ObjectEntry entry;
            entry.name = object.filename().string();
            entry.category = category.filename().string();
            entry.mesh = (fs::path(entry.category) / entry.name / best).generic_string();
            entry.mesh_path = (object / best).string();
            entry.scale_to_mm = unit.mm_per_unit;
            entry.scale_source = unit.source;
            set.objects.push_back(std::move(entry));
        }
    }
    if (set.objects.empty())
        throw Error(root, "no mesh files found in <category>/<object>/ folders below it");
    std::sort(set.objects.begin(), set.objects.end(), [](const auto& a, const auto& b) {
        return std::tie(a.category, a.name) < std::tie(b.category, b.name);
    });
    std::map<std::string, const ObjectEntry*> by_name;
    for (const ObjectEntry& e : set.objects) {
        auto [it, inserted] = by_name.emplace(e.name, &e);
        if (!inserted)
            throw Error(root, "two objects are named " + in_quotes(e.name) + " (" +
                                  it->second->mesh + " and " + e.mesh + "); names must be unique");
    }
    return set;
}

ObjectSet open_object_set(const std::string& path, const UnitRequest& unit) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw Error(path, "object set not found");
    if (fs::is_regular_file(status)) return read_object_set_manifest(path);
    const fs::path manifest = fs::path(path) / "objectset.json";
    if (fs::is_regular_file(manifest, ec)) return read_object_set_manifest(manifest.string());
    return discover_object_tree(path, unit);
}

}  // namespace ov9d
