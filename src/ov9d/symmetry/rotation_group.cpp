#include "ov9d/symmetry/rotation_group.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace ov9d {
namespace {

bool contains(const std::vector<Mat3>& group, const Mat3& R, double tolerance_rad) {
    for (const Mat3& g : group)
        if (rotation_angle(g.transpose() * R) < tolerance_rad) return true;
    return false;
}

// The nearest rotation, so that products of slightly-off generators stay rotations.
Mat3 orthonormalized(const Mat3& M) {
    const Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 R = svd.matrixU() * svd.matrixV().transpose();
    if (R.determinant() < 0) {
        Mat3 U = svd.matrixU();
        U.col(2) *= -1;
        R = U * svd.matrixV().transpose();
    }
    return R;
}

}  // namespace

std::vector<Mat3> rotation_group(const std::vector<Mat3>& generators, double tolerance_rad,
                                 size_t max_elements) {
    std::vector<Mat3> group{Mat3::Identity()};
    // Breadth first: each new element times each generator, until nothing new appears.
    for (size_t next = 0; next < group.size() && group.size() < max_elements; ++next) {
        for (const Mat3& g : generators) {
            const Mat3 product = orthonormalized(g * group[next]);
            if (!contains(group, product, tolerance_rad)) group.push_back(product);
            if (group.size() >= max_elements) break;
        }
    }
    return group;
}

}  // namespace ov9d
