// Mesh import: glTF/GLB through tinygltf, everything else through assimp.
#pragma once

#include <string>

#include "ov9d/mesh/mesh.h"
#include "ov9d/mesh/mesh_unit.h"
#include "ov9d/mesh/model.h"

namespace ov9d {

// Loads a mesh with node transforms applied, materials and textures. A missing or undecodable
// texture is a warning (the mesh renders untextured); an unreadable file, no triangles, or
// non-finite vertices throw ov9d::Error naming the file.
Mesh load_mesh(const std::string& path);

// load_mesh() and canonicalize() in the unit choose_unit() picks from the file's declared unit
// and `explicit_unit`; warns (naming the file) where the explicit one overrides the file's. The
// choice is kept in Model::unit. A non-positive explicit scale throws ov9d::Error.
Model load_model(const std::string& path, const UnitRequest& explicit_unit = {});

}  // namespace ov9d
