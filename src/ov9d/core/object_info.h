// What the data model knows of an object: identity, extent and symmetries (BOP's models_info).
#pragma once

#include <string>
#include <vector>

#include "ov9d/core/transform.h"

namespace ov9d {

// A rotation about `axis` through `offset` (model frame, mm) by any angle leaves the object
// unchanged (BOP's `symmetries_continuous`).
struct ContinuousSymmetry {
    Vec3 axis = Vec3::UnitZ();
    Vec3 offset = Vec3::Zero();
};

enum class SymmetryClass { None, Discrete, Continuous };

// "none", "discrete", "continuous"; and the paper's short names NS / DS / CS.
const char* symmetry_class_name(SymmetryClass c);
const char* symmetry_class_short_name(SymmetryClass c);
SymmetryClass parse_symmetry_class(const std::string& name);  // throws ov9d::Error

struct ObjectInfo {
    int obj_id = 0;
    std::string name;
    std::string category;
    Vec3 bbox_min_mm = Vec3::Zero();   // BOP min_x, min_y, min_z
    Vec3 bbox_size_mm = Vec3::Zero();  // BOP size_x, size_y, size_z
    double diameter_mm = 0.0;          // largest distance between two vertices
    // BOP's symmetries_discrete: model_from_model transforms other than the identity,
    // translation in mm.
    std::vector<RigidTransform> symmetries_discrete;
    std::vector<ContinuousSymmetry> symmetries_continuous;

    // Continuous wins over discrete: an object with both is rotation-invariant about an axis.
    SymmetryClass symmetry_class() const;
    // ‖bbox size‖, the NOCS normaliser.
    double diagonal_mm() const { return bbox_size_mm.norm(); }
};

// bop_toolkit's `misc.get_symmetry_transformations`: identity + discrete symmetries, each
// continuous symmetry discretised into n = ceil(π / max_step) rotations of step 2π/n (starting at
// the identity) about its axis through its offset, combined as continuous ∘ discrete. The first
// element is always the identity.
std::vector<RigidTransform> symmetry_transformations(const ObjectInfo& info,
                                                     double max_step_rad = 0.01);

}  // namespace ov9d
