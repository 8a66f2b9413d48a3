// Nearest-neighbour queries on a fixed point set (a k-d tree from nanoflann, which no other
// file sees).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace ov9d {

class NearestPointIndex {
  public:
    // Keeps a copy of the points; their order gives the indices nearest() returns.
    explicit NearestPointIndex(std::vector<Eigen::Vector3f> points);
    ~NearestPointIndex();
    NearestPointIndex(const NearestPointIndex&) = delete;
    NearestPointIndex& operator=(const NearestPointIndex&) = delete;

    // Index of the point nearest `query`, and its squared distance. Thread-safe.
    int nearest(const Eigen::Vector3f& query, float* distance_sq) const;
    const std::vector<Eigen::Vector3f>& points() const;

  private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

}  // namespace ov9d
