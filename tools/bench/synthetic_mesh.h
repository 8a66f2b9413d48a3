// A large synthetic mesh for the memory benchmark, built in memory in the model frame (mm,
// origin at the bbox centre), so no loader or canonicalisation sits between it and the BVH.
#pragma once

#include "ov9d/mesh/mesh.h"

namespace ov9d {

// A sphere of radius ~`radius_mm` with sinusoidal bumps (so the BVH sees a real surface, not a
// perfect sphere), `rings` latitude bands × `segments` longitude steps: 2·segments·(rings − 1)
// triangles. Per-corner lat-long UVs like a scanned, textured object; one material.
Mesh bumpy_sphere(int rings, int segments, double radius_mm);

}  // namespace ov9d
