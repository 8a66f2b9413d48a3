// The two importers behind load_mesh(). Both return a mesh with node transforms applied and
// uvs in Mesh::corner_uvs' convention; load_mesh() checks files before and meshes after.
#pragma once

#include <string>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

Mesh import_with_assimp(const std::string& path);
Mesh import_gltf(const std::string& path);

// Whether assimp has a reader for the extension (".obj"; any case).
bool assimp_reads_extension(const std::string& extension);

}  // namespace ov9d
