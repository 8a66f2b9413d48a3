// Mesh import: glTF/GLB through tinygltf, everything else through assimp.
#pragma once

#include <string>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

// Loads a mesh with node transforms applied, materials and textures. A missing or undecodable
// texture is a warning (the mesh renders untextured); an unreadable file, no triangles, or
// non-finite vertices throw ov9d::Error naming the file.
Mesh load_mesh(const std::string& path);

}  // namespace ov9d
