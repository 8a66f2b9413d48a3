// The sampling routines against their own densities, by χ² tests: the BSDF's sample() against
// its pdf() and the environment map's importance sampling against its pdf(). A mismatch (a
// wrong Jacobian, a lobe chosen with one probability and weighted with another) biases every
// MIS-weighted estimate while each function alone still looks plausible.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <random>
#include <string>

#include "chi2.h"
#include "ov9d/render/bsdf.h"
#include "ov9d/render/environment.h"

namespace ov9d {
namespace {

constexpr double kSignificance = 0.01;  // for the whole family of tests below
constexpr int kTests = 6 + 3;           // BSDF cases + environment cases
constexpr int kSamples = 1000000;

// Uniform [0, 1) doubles from a fixed-seed generator the standard specifies bit for bit.
struct Uniform {
    std::mt19937_64 engine;
    explicit Uniform(std::uint64_t seed) : engine(seed) {}
    double operator()() { return double(engine() >> 11) * 0x1.0p-53; }
};

// Directions by (cos θ, φ) about +z: the measure dω = d(cos θ) dφ.
Vec3 direction(double cos_theta, double phi) {
    const double s = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

constexpr int kCosBins = 20, kPhiBins = 40;  // over the whole sphere: cos θ ∈ [−1, 1]

int cell_of(const Vec3& w) {
    const double c = std::clamp(w.z(), -1.0, 1.0);
    double phi = std::atan2(w.y(), w.x());
    if (phi < 0) phi += 2 * M_PI;
    const int i = std::clamp(int((c + 1) / 2 * kCosBins), 0, kCosBins - 1);
    const int j = std::clamp(int(phi / (2 * M_PI) * kPhiBins), 0, kPhiBins - 1);
    return i * kPhiBins + j;
}

// Expected counts: n × the density integrated over each cell.
template <class Pdf>
std::vector<double> expected_counts(const Pdf& pdf, double n) {
    std::vector<double> expected(kCosBins * kPhiBins);
    for (int i = 0; i < kCosBins; ++i)
        for (int j = 0; j < kPhiBins; ++j) {
            const double c0 = -1 + 2.0 * i / kCosBins, c1 = -1 + 2.0 * (i + 1) / kCosBins;
            const double p0 = 2 * M_PI * j / kPhiBins, p1 = 2 * M_PI * (j + 1) / kPhiBins;
            expected[i * kPhiBins + j] =
                n * test::adaptive_simpson_2d(
                        [&](double c, double phi) { return pdf(direction(c, phi)); }, c0, p0, c1,
                        p1, 1e-7, 6);
        }
    return expected;
}

struct BsdfCase {
    const char* name;
    BsdfParams params;
    double wo_theta_deg;
    double shading_tilt_deg = 0;  // shading normal tilted from the geometric one (+z)
};

BsdfParams params(float metallic, float roughness, float specular_weight = 1.0f) {
    BsdfParams p;
    p.base_color = Rgb(0.7f, 0.5f, 0.3f);
    p.metallic = metallic;
    p.roughness = roughness;
    p.f0 = gltf_f0(p.base_color, metallic);
    p.specular_weight = specular_weight;
    return p;
}

class BsdfChi2 : public ::testing::TestWithParam<BsdfCase> {};

TEST_P(BsdfChi2, SampleFollowsPdf) {
    const BsdfCase& c = GetParam();
    const double theta = c.wo_theta_deg * M_PI / 180, tilt = c.shading_tilt_deg * M_PI / 180;
    const Vec3 ng = Vec3::UnitZ(), ns(std::sin(tilt), 0, std::cos(tilt));
    const Vec3 wo(std::sin(theta) * std::cos(0.7), std::sin(theta) * std::sin(0.7),
                  std::cos(theta));
    const Bsdf bsdf(c.params, ns, ng, wo);
    Uniform u(0x5eed + std::uint64_t(c.wo_theta_deg));
    std::vector<double> observed(kCosBins * kPhiBins, 0.0);
    for (int k = 0; k < kSamples; ++k) {
        const double u_lobe = u();
        const Vec2 uv(u(), u());
        BsdfSample s;
        if (bsdf.sample(u_lobe, uv, &s)) observed[cell_of(s.wi)] += 1;
    }
    // Rejected samples (a microfacet reflection below the horizon) are where pdf() is 0, so
    // the density integrates to the accepted fraction and the counts compare as they are.
    const std::vector<double> expected =
        expected_counts([&](const Vec3& wi) { return bsdf.pdf(wi); }, kSamples);
    const test::Chi2Result r = test::chi2_test(observed, expected, kSignificance, kTests);
    EXPECT_TRUE(r.pass) << c.name << ": " << r.message;
}

INSTANTIATE_TEST_SUITE_P(
    Lobes, BsdfChi2,
    ::testing::Values(
        BsdfCase{"lambert", params(0, 1, 0), 30}, BsdfCase{"rough dielectric", params(0, 0.5f), 60},
        BsdfCase{"glossy metal", params(1, 0.4f), 20},
        BsdfCase{"rough metal at grazing view", params(1, 1), 80},
        BsdfCase{"plastic, tilted shading normal", params(0, 0.6f), 45, 20},
        // n·ωo < 0: the glossy lobe turns about specular_normal, Lambert about reflection_normal.
        BsdfCase{"glossy plastic on a silhouette", params(0, 0.3f), 78, -25}),
    // Test names from the case names ("rough_dielectric"), not the struct's bytes.
    [](const ::testing::TestParamInfo<BsdfCase>& info) {
        std::string name;
        for (const char* c = info.param.name; *c; ++c)
            if (std::isalnum(static_cast<unsigned char>(*c)))
                name += *c;
            else if (!name.empty() && name.back() != '_')
                name += '_';
        return name;
    });

// A 32×16 lat-long map: dim sky, a bright sun texel, a warm band; luminance × sin θ decides
// where samples go.
Environment test_map(const Mat3& env_from_cam) {
    const int w = 32, h = 16;
    std::vector<Rgb> texels(w * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            texels[y * w + x] = Rgb(0.1f + 0.02f * x, 0.2f, 0.3f + 0.05f * y);
    texels[3 * w + 5] = Rgb(40, 38, 30);                 // the sun
    for (int x = 0; x < w; ++x) texels[9 * w + x] *= 4;  // a band below the horizon
    texels[12 * w + 20] = Rgb::Zero();                   // a black texel: density 0
    return Environment(texels, w, h, Rgb(1, 1, 1), env_from_cam);
}

// The environment is binned over the lat-long parameters (u, v) of its own frame, two cells per
// texel each way: its density is constant in (u, v) over a texel, so samples must also spread
// evenly inside each texel. The expected counts integrate pdf(ω) dω = pdf(ω) 2π² sin θ du dv
// by the midpoint rule, exact for a density constant over each cell.
constexpr int kU = 64, kV = 32;

Vec3 from_uv(double u, double v) {
    const double phi = (u - 0.5) * 2 * M_PI, theta = v * M_PI;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

int uv_cell_of(const Vec3& w) {
    double u = 0.5 + std::atan2(w.x(), -w.z()) / (2 * M_PI);
    u -= std::floor(u);
    const double v = std::acos(std::clamp(w.y(), -1.0, 1.0)) / M_PI;
    return std::clamp(int(v * kV), 0, kV - 1) * kU + std::clamp(int(u * kU), 0, kU - 1);
}

test::Chi2Result environment_chi2(const Environment& env, const Mat3& env_from_cam,
                                  std::uint64_t seed) {
    Uniform u(seed);
    std::vector<double> observed(kU * kV, 0.0);
    for (int k = 0; k < kSamples; ++k) {
        const Vec2 uv(u(), u());
        Vec3 dir_cam;
        Rgb radiance;
        double pdf;
        if (env.sample(uv, &dir_cam, &radiance, &pdf))
            observed[uv_cell_of(env_from_cam * dir_cam)] += 1;
    }
    constexpr int kSub = 8;  // midpoints per cell and axis
    std::vector<double> expected(kU * kV, 0.0);
    for (int y = 0; y < kV; ++y)
        for (int x = 0; x < kU; ++x) {
            double sum = 0;
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx) {
                    const double cu = (x + (sx + 0.5) / kSub) / kU;
                    const double cv = (y + (sy + 0.5) / kSub) / kV;
                    const Vec3 dir_cam = env_from_cam.transpose() * from_uv(cu, cv);
                    sum += env.pdf(dir_cam) * 2 * M_PI * M_PI * std::sin(M_PI * cv);
                }
            expected[y * kU + x] = kSamples * sum / (kSub * kSub * kU * kV);
        }
    return test::chi2_test(observed, expected, kSignificance, kTests);
}

TEST(EnvironmentChi2, ConstantSamplesTheSphereUniformly) {
    const Environment env(Rgb(0.5f, 0.5f, 0.5f));
    const test::Chi2Result r = environment_chi2(env, Mat3::Identity(), 11);
    EXPECT_TRUE(r.pass) << r.message;
}

TEST(EnvironmentChi2, MapSampleFollowsPdf) {
    const Environment env = test_map(Mat3::Identity());
    const test::Chi2Result r = environment_chi2(env, Mat3::Identity(), 12);
    EXPECT_TRUE(r.pass) << r.message;
}

TEST(EnvironmentChi2, RotatedMapSampleFollowsPdf) {
    const Mat3 env_from_cam = axis_angle(Vec3(1, -2, 0.5), 0.8);
    const Environment env = test_map(env_from_cam);
    const test::Chi2Result r = environment_chi2(env, env_from_cam, 13);
    EXPECT_TRUE(r.pass) << r.message;
}

}  // namespace
}  // namespace ov9d
