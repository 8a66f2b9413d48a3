#include "ov9d/physics/convex_hull.h"

#include <cmath>

#include <LinearMath/btConvexHullComputer.h>

namespace ov9d {
namespace {

using Edge = btConvexHullComputer::Edge;

// The hull's vertices as the input points they are. Bullet's own coordinates have been through
// a grid of about 20,000 steps across the hull (and floats): 8 µm off for a 155 mm bunny.
std::vector<Vec3> input_vertices(const btConvexHullComputer& hull, const std::vector<Vec3>& input) {
    std::vector<Vec3> out;
    const bool indexed = hull.original_vertex_index.size() == hull.vertices.size();
    for (int i = 0; i < hull.vertices.size(); ++i) {
        const btVector3& v = hull.vertices[i];
        out.push_back(indexed ? input[hull.original_vertex_index[i]] : Vec3(v.x(), v.y(), v.z()));
    }
    return out;
}

// Newell's normal (robust for polygons with nearly collinear corners) through the corners' mean.
void add_plane(const Edge* first, const std::vector<Vec3>& vertices, ConvexHull* hull) {
    Vec3 normal = Vec3::Zero(), centre = Vec3::Zero();
    int corners = 0;
    const Edge* e = first;
    do {
        const Vec3& a = vertices[e->getSourceVertex()];
        const Vec3& b = vertices[e->getTargetVertex()];
        normal += a.cross(b);
        centre += a;
        ++corners;
        e = e->getNextEdgeOfFace();
    } while (e != first);
    if (normal.norm() == 0) return;
    normal.normalize();
    hull->planes.emplace_back(normal, normal.dot(centre / corners));
}

// Tetrahedra from one vertex to each face's triangle fan.
Vec3 volume_centroid(const btConvexHullComputer& hull, const std::vector<Vec3>& vertices) {
    const Vec3 apex = vertices[0];
    double volume = 0;
    Vec3 moment = Vec3::Zero();
    for (int f = 0; f < hull.faces.size(); ++f) {
        const Edge* first = &hull.edges[hull.faces[f]];
        const Vec3 a = vertices[first->getSourceVertex()];
        for (const Edge* e = first->getNextEdgeOfFace();
             e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace()) {
            const Vec3 b = vertices[e->getSourceVertex()], c = vertices[e->getTargetVertex()];
            const double v = (a - apex).dot((b - apex).cross(c - apex)) / 6;
            volume += v;
            moment += v * (apex + a + b + c) / 4;
        }
    }
    if (std::abs(volume) > 0) return moment / volume;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& v : vertices) mean += v;
    return mean / double(vertices.size());
}

}  // namespace

ConvexHull convex_hull(const std::vector<Vec3>& points) {
    btConvexHullComputer computer;
    computer.compute(points[0].data(), int(sizeof(Vec3)), int(points.size()), 0, 0);
    ConvexHull hull;
    hull.vertices = input_vertices(computer, points);
    for (int f = 0; f < computer.faces.size(); ++f)
        add_plane(&computer.edges[computer.faces[f]], hull.vertices, &hull);
    hull.volume_centroid = volume_centroid(computer, hull.vertices);
    return hull;
}

}  // namespace ov9d
