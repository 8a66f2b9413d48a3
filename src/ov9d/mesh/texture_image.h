// Textures in and out of image files, through OpenImageIO.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "ov9d/mesh/mesh.h"

namespace ov9d {

// Decodes an image file into 8-bit texels (first four channels at most). Returns nothing and
// sets `why` if the file is missing or cannot be decoded: a bad texture is the caller's warning,
// not an error.
std::optional<Texture> read_texture_file(const std::string& path, std::string* why);

// The same for an image held in memory (embedded in a GLB or FBX); `source` names it in
// Texture::source.
std::optional<Texture> read_texture_memory(const void* bytes, std::size_t size,
                                           const std::string& source, std::string* why);

// Writes the texels as PNG, atomically; throws ov9d::Error naming `path`.
void write_texture_png(const Texture& texture, const std::string& path);

// Nearest texel at `uv` in Mesh::corner_uvs' convention (v down from the top row), repeating
// outside [0, 1); channels past Texture::channels read as 255.
std::array<std::uint8_t, 4> texel_nearest(const Texture& texture, const Eigen::Vector2f& uv);

}  // namespace ov9d
