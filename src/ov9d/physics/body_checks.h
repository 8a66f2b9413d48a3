// What settle() and place_without_overlap() refuse before Bullet sees anything: Bullet takes NaN
// without complaint and returns NaN, or asserts in a debug build.
#pragma once

#include <string>

#include "ov9d/physics/settle.h"

namespace ov9d {

// Throws ov9d::Error naming the body: no mesh, a mass that is not positive and finite, a start
// pose or velocity that is not finite, a rotation that is not one, a non-finite vertex.
void check_body(const PhysicsBody& body, const std::string& name);

// Throws ov9d::Error ("physics settings") for values no simulation can run with.
void check_physics_settings(const PhysicsSettings& settings, const Room& room);

}  // namespace ov9d
