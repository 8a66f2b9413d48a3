// The canonical model as BOP stores it: binary little-endian PLY in mm with per-vertex normals,
// texture coordinates (texture_u, texture_v) and a `comment TextureFile <name>` line.
// texture_v follows OpenGL, as bop_toolkit's renderers read it: v = 0 is the image's bottom row,
// so texture_v = 1 - Mesh::corner_uvs' v. No vertex colours are written.
#pragma once

#include <string>

#include "ov9d/mesh/model.h"

namespace ov9d {

// Writes `path` atomically. If the model has a base-colour texture it is written beside the PLY
// as `<stem>.png` (atomically, before the PLY) and named in the header; a PLY holds one texture,
// so with several the one most triangles use wins (with a warning). Vertices are split where
// corner attributes differ. A mesh without normals gets area-weighted vertex normals.
void write_bop_ply(const Model& model, const std::string& path);

}  // namespace ov9d
