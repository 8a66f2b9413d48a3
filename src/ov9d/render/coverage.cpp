#include "ov9d/render/coverage.h"

#include <algorithm>
#include <cmath>

namespace ov9d {

std::vector<std::uint8_t> projected_coverage(const FrameScene& scene, const Camera& cam,
                                             bool include_lights) {
    const int W = cam.width, H = cam.height;
    std::vector<std::uint8_t> covered(size_t(W) * H, 0);
    auto mark = [&](const std::vector<Vec3>& corners_cam) {
        double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
        for (const Vec3& p : corners_cam) {
            if (p.z() <= 1e-6) {  // reaches behind the camera: the projection is unbounded
                std::fill(covered.begin(), covered.end(), 1);
                return;
            }
            const Vec2 uv = cam.project(p);
            u0 = std::min(u0, uv.x());
            u1 = std::max(u1, uv.x());
            v0 = std::min(v0, uv.y());
            v1 = std::max(v1, uv.y());
        }
        const int x0 = int(std::clamp(std::floor(u0) - 1, 0.0, double(W)));
        const int x1 = int(std::clamp(std::ceil(u1) + 1, 0.0, double(W)));
        const int y0 = int(std::clamp(std::floor(v0) - 1, 0.0, double(H)));
        const int y1 = int(std::clamp(std::ceil(v1) + 1, 0.0, double(H)));
        for (int y = y0; y < y1; ++y)
            std::fill(covered.begin() + size_t(y) * W + x0, covered.begin() + size_t(y) * W + x1,
                      1);
    };
    for (const RenderInstance& inst : scene.instances()) {
        std::vector<Vec3> corners;
        const Vec3 lo = inst.shape->bbox_min(), hi = inst.shape->bbox_max();
        for (int c = 0; c < 8; ++c)
            corners.push_back(inst.cam_from_model * Vec3((c & 1) ? hi.x() : lo.x(),
                                                         (c & 2) ? hi.y() : lo.y(),
                                                         (c & 4) ? hi.z() : lo.z()));
        mark(corners);
    }
    if (include_lights)
        for (const RectLight& r : scene.rect_lights())
            mark({r.corner, r.corner + r.edge_u, r.corner + r.edge_v,
                  r.corner + r.edge_u + r.edge_v});
    return covered;
}

}  // namespace ov9d
