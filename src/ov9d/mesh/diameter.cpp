// diameter(): the largest distance between two points, exactly, without comparing all pairs.
// Points that cannot beat a quick lower bound are dropped first; only convex-hull vertices can
// be ends of the diameter, so qhull then cuts the rest down to its hull, whose vertices go
// through a branch-and-bound pair search (or plain pairs when few). Flat input, on which a 3D
// hull is undefined, goes through a 2D hull instead.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <vector>

#include <libqhull_r/libqhull_r.h>
#include <Eigen/Eigenvalues>

#include "ov9d/mesh/model.h"

namespace ov9d {

namespace {

using Points = std::vector<Eigen::Vector3d>;

// Below these sizes comparing all pairs costs less than anything cleverer.
constexpr std::size_t kBruteForcePoints = 2000;
constexpr std::size_t kLeafPoints = 16;

double brute_force_squared(const Points& p) {
    double best = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            best = std::max(best, (p[i] - p[j]).squaredNorm());
    return best;
}

// Indices of the 3D hull's vertices, plus the points qhull judged coplanar with a facet (within
// round-off of the hull, so possibly ends of the diameter); empty if qhull failed, which it does
// on flat or collinear input.
std::vector<int> hull_vertices_3d(const Points& points) {
    std::vector<coordT> coords(points.size() * 3);
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];

    auto qh_storage = std::make_unique<qhT>();
    qhT* qh = qh_storage.get();
    // qhull prints its errors; they are answered by the fallback, not shown.
    std::unique_ptr<FILE, int (*)(FILE*)> sink(std::fopen("/dev/null", "w"), &std::fclose);
    FILE* errfile = sink ? sink.get() : stderr;
    qh_zero(qh, errfile);
    char options[] = "qhull Qt Qc";
    const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                      options, nullptr, errfile);
    std::vector<int> ids;
    if (exitcode == 0) {
        vertexT* vertex;
        facetT* facet;
        pointT *point, **pointp;
        FORALLvertices ids.push_back(qh_pointid(qh, vertex->point));
        FORALLfacets {
            FOREACHpoint_(facet->coplanarset) ids.push_back(qh_pointid(qh, point));
        }
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        ids.erase(std::remove_if(ids.begin(), ids.end(),
                                 [&](int id) { return id < 0 || id >= int(points.size()); }),
                  ids.end());
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return ids;
}

double cross_2d(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Flat input: the points in the plane of least spread, and their 2D hull (Andrew's monotone
// chain, collinear points kept so that nothing on the boundary is lost).
std::vector<int> hull_vertices_planar(const Points& points) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= double(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d u = eig.eigenvectors().col(2), v = eig.eigenvectors().col(1);

    std::vector<Eigen::Vector2d> q(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        q[i] = {(points[i] - mean).dot(u), (points[i] - mean).dot(v)};
    std::vector<int> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return q[a].x() < q[b].x() || (q[a].x() == q[b].x() && q[a].y() < q[b].y());
    });
    std::vector<int> hull;
    auto chain = [&](auto begin, auto end) {
        const std::size_t start = hull.size();
        for (auto it = begin; it != end; ++it) {
            while (hull.size() >= start + 2 &&
                   cross_2d(q[hull[hull.size() - 2]], q[hull.back()], q[*it]) < 0)
                hull.pop_back();
            hull.push_back(*it);
        }
    };
    chain(order.begin(), order.end());
    chain(order.rbegin(), order.rend());
    std::sort(hull.begin(), hull.end());
    hull.erase(std::unique(hull.begin(), hull.end()), hull.end());
    return hull;
}

struct Box {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
};

double max_distance_squared(const Box& a, const Box& b) {
    double d = 0;
    for (int k = 0; k < 3; ++k) {
        const double e = std::max(a.hi[k] - b.lo[k], b.hi[k] - a.lo[k]);
        d += e * e;
    }
    return d;
}

// A kd-tree whose node pairs are searched for the farthest pair, skipping every pair of boxes
// that cannot beat the best distance so far.
class FarthestPairSearch {
  public:
    FarthestPairSearch(const Points& points, double best_squared)
        : points_(points), best_(best_squared) {
        order_.resize(points.size());
        std::iota(order_.begin(), order_.end(), 0);
        build(0, order_.size());
    }

    double run() {
        visit(0, 0);
        return best_;
    }

  private:
    struct Node {
        Box box;
        std::size_t begin, end;
        int left = -1, right = -1;
        bool leaf() const { return left < 0; }
    };

    int build(std::size_t begin, std::size_t end) {
        Node node;
        node.begin = begin;
        node.end = end;
        for (std::size_t i = begin; i < end; ++i) {
            node.box.lo = node.box.lo.cwiseMin(points_[order_[i]]);
            node.box.hi = node.box.hi.cwiseMax(points_[order_[i]]);
        }
        const int index = static_cast<int>(nodes_.size());
        nodes_.push_back(node);
        if (end - begin > kLeafPoints) {
            int axis;
            (node.box.hi - node.box.lo).maxCoeff(&axis);
            const std::size_t mid = begin + (end - begin) / 2;
            std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                             [&](int a, int b) { return points_[a][axis] < points_[b][axis]; });
            const int left = build(begin, mid);
            const int right = build(mid, end);
            nodes_[index].left = left;
            nodes_[index].right = right;
        }
        return index;
    }

    void visit(int a, int b) {
        const Node& A = nodes_[a];
        const Node& B = nodes_[b];
        if (max_distance_squared(A.box, B.box) <= best_) return;
        if (A.leaf() && B.leaf()) {
            for (std::size_t i = A.begin; i < A.end; ++i)
                for (std::size_t j = (a == b ? i + 1 : B.begin); j < B.end; ++j)
                    best_ =
                        std::max(best_, (points_[order_[i]] - points_[order_[j]]).squaredNorm());
            return;
        }
        if (a == b) {
            visit(A.left, A.right);
            visit(A.left, A.left);
            visit(A.right, A.right);
            return;
        }
        // Split the larger box; try the more promising half first so the bound tightens early.
        const bool split_a = B.leaf() || (!A.leaf() && (A.box.hi - A.box.lo).squaredNorm() >=
                                                           (B.box.hi - B.box.lo).squaredNorm());
        const int keep = split_a ? b : a;
        const Node& split = split_a ? A : B;
        int first = split.left, second = split.right;
        if (max_distance_squared(nodes_[second].box, nodes_[keep].box) >
            max_distance_squared(nodes_[first].box, nodes_[keep].box))
            std::swap(first, second);
        visit(first, keep);
        visit(second, keep);
    }

    const Points& points_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
    double best_;
};

// A lower bound on the squared diameter from a few farthest-point hops, which end near it.
double hop_lower_bound(const Points& points) {
    double best = 0;
    std::size_t at = 0;
    for (int hop = 0; hop < 4; ++hop) {
        std::size_t next = at;
        double d2 = -1;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double d = (points[i] - points[at]).squaredNorm();
            if (d > d2) d2 = d, next = i;
        }
        best = std::max(best, d2);
        at = next;
    }
    return best;
}

// Drops the points that cannot end a pair longer than `bound`: p only can if
// |p - c| + max_q |q - c| > bound. Both ends of the diameter survive whenever it beats the bound.
void drop_points_within(double bound, Points* points) {
    Box box;
    for (const auto& p : *points) box.lo = box.lo.cwiseMin(p), box.hi = box.hi.cwiseMax(p);
    const Eigen::Vector3d c = 0.5 * (box.lo + box.hi);
    double radius = 0;
    for (const auto& p : *points) radius = std::max(radius, (p - c).norm());
    points->erase(
        std::remove_if(points->begin(), points->end(),
                       [&](const Eigen::Vector3d& p) { return (p - c).norm() + radius <= bound; }),
        points->end());
}

}  // namespace

double diameter(const std::vector<Eigen::Vector3f>& points) {
    if (points.size() < 2) return 0.0;
    Points p(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) p[i] = points[i].cast<double>();
    if (p.size() <= kBruteForcePoints) return std::sqrt(brute_force_squared(p));

    // Cheap pruning first: on an elongated scan it leaves a few hundred points for the hull.
    const double lower = hop_lower_bound(p);
    drop_points_within(std::sqrt(lower), &p);
    if (p.size() <= kBruteForcePoints) return std::sqrt(std::max(lower, brute_force_squared(p)));

    std::vector<int> hull = hull_vertices_3d(p);
    if (hull.size() < 2) hull = hull_vertices_planar(p);
    Points candidates;
    candidates.reserve(hull.size());
    for (int id : hull) candidates.push_back(p[id]);
    if (candidates.size() <= kBruteForcePoints)
        return std::sqrt(std::max(lower, brute_force_squared(candidates)));
    return std::sqrt(FarthestPairSearch(candidates, lower).run());
}

}  // namespace ov9d
