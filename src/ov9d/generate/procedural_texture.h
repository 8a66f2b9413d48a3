// The room's procedural textures (a checker, value noise, tiles with grout, wood grain), made
// from the parameters sample_multi_scene draws: the same parameters, the same texels, on any
// machine. Each repeats seamlessly (its periods are whole per side), as the room tiles it.
#pragma once

#include "ov9d/mesh/mesh.h"
#include "ov9d/scene/multi_scene.h"

namespace ov9d {

// The texture's side in texels: size_px, or for the checker and the tiles the largest multiple
// of their period not above it, so that every square and tile has the same whole size.
int procedural_texture_side(const ProceduralTextureParams& params);

// A square RGB texture (8-bit sRGB, as textures are stored), repeating in u and v:
// - checker: `period` × `period` squares (period even), colour_a where their indices' sum is
//   even, colour_b elsewhere;
// - noise: 4 octaves of periodic value noise (quintic interpolation, lattice of `period` cells
//   doubling per octave, amplitude halving), mixing colour_a (0) into colour_b (1);
// - tiles: `period` × `period` tiles of colour_a, each ±8% in brightness, with grout of
//   colour_b along their top and left edges, `grout_fraction` of the pitch wide (1 texel at
//   least when positive);
// - wood: `period` grain lines across v, colour_a between them darkening to colour_b on them,
//   displaced along v by `turbulence` line spacings of periodic noise.
// Throws ov9d::Error on parameters the recipe could not give (a period below 1, an odd
// checker).
Texture procedural_texture(const ProceduralTextureParams& params);

}  // namespace ov9d
