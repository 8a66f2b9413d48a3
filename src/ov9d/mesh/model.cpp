#include "ov9d/mesh/model.h"

#include <cmath>
#include <limits>

#include "ov9d/core/error.h"

namespace ov9d {

void bounding_box(const std::vector<Eigen::Vector3f>& positions, Eigen::Vector3d* min,
                  Eigen::Vector3d* size) {
    if (positions.empty()) {
        *min = Eigen::Vector3d::Zero();
        *size = Eigen::Vector3d::Zero();
        return;
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const Eigen::Vector3f& p : positions) {
        const Eigen::Vector3d q = p.cast<double>();
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    *min = lo;
    *size = hi - lo;
}

Model canonicalize(Mesh mesh, double scale_to_mm) {
    if (!std::isfinite(scale_to_mm) || !(scale_to_mm > 0))
        throw Error(mesh.source, "scale to millimetres must be a positive number, not " +
                                     std::to_string(scale_to_mm));
    if (mesh.positions.empty()) throw Error(mesh.source, "has no vertices");

    Eigen::Vector3d min, size;
    bounding_box(mesh.positions, &min, &size);
    // Scale and shift in double, round once: the centre of a metre-unit scan far from its
    // origin would otherwise lose the float's low bits twice.
    const Eigen::Vector3d centre_mm = (min + 0.5 * size) * scale_to_mm;
    for (Eigen::Vector3f& p : mesh.positions) {
        p = (p.cast<double>() * scale_to_mm - centre_mm).cast<float>();
        if (!p.allFinite()) throw Error(mesh.source, "scaling to millimetres overflows a float");
    }

    Model model;
    bounding_box(mesh.positions, &min, &size);
    model.info.bbox_size_mm = size;
    model.info.bbox_min_mm = -0.5 * size;
    model.info.diameter_mm = diameter(mesh.positions);
    model.unit.mm_per_unit = scale_to_mm;
    model.unit.declared = mesh.unit;
    model.mesh = std::move(mesh);
    return model;
}

}  // namespace ov9d
