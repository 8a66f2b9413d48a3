#include "ov9d/mesh/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <system_error>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/mesh/importers.h"
#include "ov9d/mesh/mesh_builder.h"

namespace ov9d {

namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// assimp's OFF and PLY readers size their arrays from the header's counts before reading any
// data, so a corrupt count (assimp's own OutOfMemory.off test file) exhausts memory instead of
// failing. Every declared element takes at least a byte of the file, which bounds them.
void check_declared_counts(const std::string& path, const std::string& ext,
                           std::uintmax_t file_size) {
    if (ext != ".off" && ext != ".ply") return;
    std::ifstream in(path, std::ios::binary);
    std::string line;
    auto too_many = [&](long double count, const std::string& what) {
        if (count > static_cast<long double>(file_size))
            throw Error(path, "header declares " + what + " than a " + std::to_string(file_size) +
                                  "-byte file can hold");
    };
    if (ext == ".ply") {
        for (int lines = 0; lines < 1000 && std::getline(in, line); ++lines) {
            std::istringstream words(line);
            std::string keyword, name;
            long double count = 0;
            words >> keyword;
            if (keyword == "end_header") break;
            if (keyword == "element" && (words >> name >> count))
                too_many(count, "more '" + name + "' elements");
        }
        return;
    }
    // OFF: a header word ending in OFF (COFF, NOFF, ...), then vertex, face and edge counts,
    // possibly on the same line, with # comments anywhere.
    std::vector<long double> counts;
    bool seen_header = false;
    for (int lines = 0; lines < 1000 && counts.size() < 2 && std::getline(in, line); ++lines) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string word;
        while (counts.size() < 2 && (words >> word)) {
            if (!seen_header && word.find("OFF") != std::string::npos) {
                seen_header = true;
                continue;
            }
            seen_header = true;
            std::istringstream number(word);
            long double v;
            if (!(number >> v)) return;  // not a form we know: let assimp judge it
            counts.push_back(v);
        }
    }
    if (counts.size() == 2) too_many(counts[0] + counts[1], "more vertices and faces");
}

}  // namespace

Mesh load_mesh(const std::string& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw Error(path, "mesh file not found");
    if (fs::is_directory(status)) throw Error(path, "is a directory, not a mesh file");
    if (!fs::is_regular_file(status)) throw Error(path, "is not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw Error(path, "cannot read: " + ec.message());
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe) throw Error(path, std::string("cannot read: ") + std::strerror(errno));
    }
    if (size == 0) throw Error(path, "mesh file is empty");

    const std::string ext = lower_extension(path);
    const bool gltf = ext == ".gltf" || ext == ".glb";
    if (!gltf && !assimp_reads_extension(ext))
        throw Error(path, "unsupported mesh format '" + ext +
                              "' (expected .obj, .ply, .stl, .glb, .gltf, .off, .dae, .fbx, .3ds "
                              "or another format assimp reads)");
    check_declared_counts(path, ext, size);

    Mesh mesh;
    try {
        mesh = gltf ? import_gltf(path) : import_with_assimp(path);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(path, "ran out of memory reading it (a corrupt element count?)");
    } catch (const std::exception& e) {
        throw Error(path, std::string("cannot read it: ") + e.what());
    }
    check_mesh(mesh);
    return mesh;
}

Model load_model(const std::string& path, const UnitRequest& explicit_unit) {
    if (explicit_unit.mm_per_unit &&
        !(std::isfinite(*explicit_unit.mm_per_unit) && *explicit_unit.mm_per_unit > 0))
        throw Error(path, explicit_unit.source + ": scale to millimetres must be a positive " +
                              "number, not " + format_scale(*explicit_unit.mm_per_unit));
    Mesh mesh = load_mesh(path);
    UnitChoice unit = choose_unit(mesh.unit, explicit_unit);
    if (!unit.warning.empty()) warn(path, unit.warning);
    Model model = canonicalize(std::move(mesh), unit.mm_per_unit);
    model.unit = std::move(unit);
    return model;
}

}  // namespace ov9d
