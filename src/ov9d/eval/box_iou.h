// 3D IoU of two 9D boxes (a pose and the extents, cam_from_model, mm).
#pragma once

#include <array>

#include "ov9d/core/pose9d.h"

namespace ov9d {

enum class IouKind {
    Oriented,  // exact: the boxes as they are (convex clipping)
    Aabb,      // each box replaced by its camera-frame axis-aligned bounding box (OV9D reports it)
};

// Exact volume of the intersection over that of the union; 0 when either box is empty.
double box_iou(const Pose9D& a, const Pose9D& b, IouKind kind = IouKind::Oriented);

// The 8 corners of a box in camera frame.
std::array<Vec3, 8> box_corners(const Pose9D& box);

}  // namespace ov9d
