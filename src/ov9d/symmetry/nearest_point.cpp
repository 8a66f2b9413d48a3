#include "ov9d/symmetry/nearest_point.h"

#include <cstdint>

#include <nanoflann.hpp>

#include "ov9d/core/error.h"

namespace ov9d {
namespace {

// nanoflann's dataset interface over a vector of points.
struct PointCloud {
    std::vector<Eigen::Vector3f> points;
    size_t kdtree_get_point_count() const { return points.size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return points[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloud>,
                                                   PointCloud, 3, std::uint32_t>;

}  // namespace

struct NearestPointIndex::Tree {
    PointCloud cloud;
    KdTree tree;
    explicit Tree(std::vector<Eigen::Vector3f> points)
        : cloud{std::move(points)}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

NearestPointIndex::NearestPointIndex(std::vector<Eigen::Vector3f> points) {
    if (points.empty()) throw Error("nearest-point index", "needs at least one point");
    tree_ = std::make_unique<Tree>(std::move(points));
}

NearestPointIndex::~NearestPointIndex() = default;

int NearestPointIndex::nearest(const Eigen::Vector3f& query, float* distance_sq) const {
    std::uint32_t index = 0;
    float d2 = 0;
    tree_->tree.knnSearch(query.data(), 1, &index, &d2);
    if (distance_sq) *distance_sq = d2;
    return static_cast<int>(index);
}

const std::vector<Eigen::Vector3f>& NearestPointIndex::points() const {
    return tree_->cloud.points;
}

}  // namespace ov9d
