#include "ov9d/mesh/mesh.h"

namespace ov9d {

bool Mesh::textured() const {
    for (const Material& m : materials)
        if (m.base_color_texture >= 0 && m.base_color_texture < static_cast<int>(textures.size()) &&
            !textures[m.base_color_texture].texels.empty())
            return true;
    return false;
}

}  // namespace ov9d
