// Start poses for objects dropped together, none overlapping another or the room: objects that
// start interpenetrating are pushed apart explosively.
#pragma once

#include <functional>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/physics/settle.h"

namespace ov9d {

// The pose of `body` (its index) at its `attempt`-th try (0, 1, …): the caller's seeded draw.
using PoseSampler = std::function<RigidTransform(int body, int attempt)>;

// Places the bodies in order, each at sample_pose(body, 0), (body, 1), … until its collision
// hull (the one settle() builds, margin included) overlaps neither a body placed before it nor
// the room, by Bullet's contact test. The bodies' own world_from_model are ignored; one whose
// mesh makes no collision shape takes its first sample untested (settle() skips it). Throws
// ov9d::Error naming the body when max_attempts samples all overlap, and for the bad input
// settle() refuses.
std::vector<RigidTransform> place_without_overlap(const std::vector<PhysicsBody>& bodies,
                                                  const Room& room, const PoseSampler& sample_pose,
                                                  int max_attempts,
                                                  const PhysicsSettings& settings = {});

}  // namespace ov9d
