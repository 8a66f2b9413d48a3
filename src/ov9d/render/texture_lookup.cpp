#include "ov9d/render/texture_lookup.h"

#include <algorithm>
#include <cmath>

#include "ov9d/render/color.h"

namespace ov9d {
namespace {

int wrap_index(int i, int n, TextureWrap mode) {
    // Inside the image every mode is the identity: no integer division for most lookups.
    if (unsigned(i) < unsigned(n)) return i;
    switch (mode) {
        case TextureWrap::Clamp:
            return i < 0 ? 0 : (i >= n ? n - 1 : i);
        case TextureWrap::Mirror: {
            int period = 2 * n;
            int m = ((i % period) + period) % period;
            return m < n ? m : period - 1 - m;
        }
        case TextureWrap::Repeat:
        default:
            return ((i % n) + n) % n;
    }
}

// Inlined into bilinear's four calls, so that a caller's unused alpha costs nothing.
template <bool Srgb>
[[gnu::always_inline]] inline Eigen::Vector4f texel(const Texture& tex, int x, int y) {
    const std::uint8_t* p = &tex.texels[(size_t(y) * tex.width + x) * tex.channels];
    Eigen::Vector4f v(0, 0, 0, 1);
    auto decode = [](std::uint8_t c) { return Srgb ? srgb8_to_linear(c) : c / 255.0f; };
    if (tex.channels <= 2) {
        float g = decode(p[0]);
        v = Eigen::Vector4f(g, g, g, tex.channels == 2 ? p[1] / 255.0f : 1.0f);
    } else {
        for (int c = 0; c < 3; ++c) v[c] = decode(p[c]);
        if (tex.channels >= 4) v[3] = p[3] / 255.0f;
    }
    return v;
}

template <bool Srgb>
Eigen::Vector4f bilinear(const Texture& tex, const Eigen::Vector2f& uv) {
    if (tex.width <= 0 || tex.height <= 0 || tex.channels <= 0 ||
        tex.texels.size() < size_t(tex.width) * tex.height * tex.channels)
        return Eigen::Vector4f(1, 1, 1, 1);
    if (!uv.allFinite()) return texel<Srgb>(tex, 0, 0);
    // Texel centres sit at (i + 0.5) / size.
    const double fx = double(uv.x()) * tex.width - 0.5, fy = double(uv.y()) * tex.height - 0.5;
    const double x0f = std::floor(fx), y0f = std::floor(fy);
    const float ax = float(fx - x0f), ay = float(fy - y0f);
    // Huge UVs would overflow int: clamp the index far outside, where every mode is defined.
    auto to_int = [](double v) { return int(std::clamp(v, -1.0e9, 1.0e9)); };
    const int x0 = to_int(x0f), y0 = to_int(y0f);
    const int xa = wrap_index(x0, tex.width, tex.wrap_u);
    const int xb = wrap_index(x0 + 1, tex.width, tex.wrap_u);
    const int ya = wrap_index(y0, tex.height, tex.wrap_v);
    const int yb = wrap_index(y0 + 1, tex.height, tex.wrap_v);
    return (1 - ay) * ((1 - ax) * texel<Srgb>(tex, xa, ya) + ax * texel<Srgb>(tex, xb, ya)) +
           ay * ((1 - ax) * texel<Srgb>(tex, xa, yb) + ax * texel<Srgb>(tex, xb, yb));
}

}  // namespace

Eigen::Vector4f texture_bilinear(const Texture& tex, const Eigen::Vector2f& uv) {
    return bilinear<false>(tex, uv);
}

Eigen::Vector4f texture_bilinear_srgb(const Texture& tex, const Eigen::Vector2f& uv) {
    return bilinear<true>(tex, uv);
}

}  // namespace ov9d
