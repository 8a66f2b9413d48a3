// bench_nocs_fit: NOCS → pose fitting on one core, ov9d's RANSAC + Umeyama against the public
// Python pose fitting (aligning.py's algorithm, tools/bench/aligning_reference.py, Debian's
// python3-numpy) on the same correspondences: time per instance as a ratio, and how close each
// gets to the similarity that made the points.
//
// The correspondences: n points of an ellipsoid's surface in NOCS (half-axes 0.3, 0.2, 0.15),
// mapped by a known similarity (s = 250 mm, a rotation, t ≈ 0.9 m) to camera points; Gaussian
// noise on the NOCS of the inliers, and a fraction of the NOCS replaced by uniform values.
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "ov9d/core/rng.h"
#include "ov9d/estimate/nocs_fit.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/npy.h"

namespace ov9d::bench {
namespace {

struct Options {
    int points = 5000;
    double outliers = 0.3;
    double noise = 0.005;
    double min_seconds = 2.0;
    int python_runs = 50;
    std::string python = "/usr/bin/python3";
    std::string script = OV9D_SOURCE_DIR "/tools/bench/aligning_reference.py";
    std::string work = "/tmp/ov9d_bench_nocs_fit";
    bool no_python = false;
};

const SimilarityTransform kTruth{250.0, axis_angle(Vec3(0.4, -1, 0.3), 2.3), Vec3(35, -20, 900)};

struct Correspondences {
    std::vector<Vec3> nocs01, cam_mm;
};

Correspondences make_correspondences(const Options& opt) {
    Rng rng(2024);
    Correspondences c;
    for (int i = 0; i < opt.points; ++i) {
        Vec3 d;
        for (int k = 0; k < 3; ++k) d[k] = rng.normal();  // one draw a statement
        const Vec3 p = d.normalized().cwiseProduct(Vec3(0.3, 0.2, 0.15));
        c.cam_mm.push_back(kTruth * p);
        Vec3 n = p + Vec3::Constant(0.5);
        for (int k = 0; k < 3; ++k) n[k] += opt.noise * rng.normal();
        if (rng.uniform() < opt.outliers)
            for (int k = 0; k < 3; ++k) n[k] = rng.uniform();
        c.nocs01.push_back(n);
    }
    return c;
}

double rotation_error_deg(const Mat3& R) {
    return rotation_angle(kTruth.R.transpose() * R) * 180.0 / M_PI;
}

void write_points(const std::string& path, const std::vector<Vec3>& points, double minus) {
    std::vector<float> data;
    for (const Vec3& p : points)
        for (int k = 0; k < 3; ++k) data.push_back(float(p[k] - minus));
    write_npy(path, {points.size(), 3}, data);
}

std::string run_python(const Options& opt, const std::string& src, const std::string& dst) {
    // One core for numpy too: its BLAS would otherwise spread the SVDs over both.
    const std::string cmd = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 '" + opt.python + "' '" +
                            opt.script + "' '" + src + "' '" + dst + "' " +
                            std::to_string(opt.python_runs);
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return "";
    std::string out;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    return pclose(pipe) == 0 ? out : "";
}

int run(const Options& opt) {
    tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
    const Correspondences c = make_correspondences(opt);
    RansacOptions ransac;
    InstanceFit fit;
    OthersLoad others;
    const RunTimes t =
        time_repeated([&] { fit = fit_nocs(c.nocs01, c.cam_mm, ransac, 7); }, opt.min_seconds, 20);
    const double ov9d_ms = 1e3 * t.median();
    const double ov9d_rot = rotation_error_deg(fit.pose.R);
    const double ov9d_t = (fit.pose.t - kTruth.t).norm();
    std::printf(
        "ov9d: %d points, %.0f%% outliers: %.3f ms per instance (median of %d), "
        "rotation error %.4f°, translation %.3f mm, scale %.3f%%, %d inliers; others "
        "used %.0f%% of the CPUs\n",
        opt.points, 100 * opt.outliers, ov9d_ms, t.runs(), ov9d_rot, ov9d_t,
        100 * std::abs(fit.nocs_scale_mm / kTruth.s - 1), fit.inliers, others.percent());

    Table table({"fitter", "ms / instance", "rotation error (°)", "translation error (mm)",
                 "scale error (%)", "points kept"});
    table.add({"ov9d RANSAC + Umeyama", fmt(ov9d_ms), fmt(ov9d_rot), fmt(ov9d_t),
               fmt(100 * std::abs(fit.nocs_scale_mm / kTruth.s - 1)), std::to_string(fit.inliers)});
    Fields fields = {{"points", std::to_string(opt.points)},
                     {"outliers", fmt(opt.outliers)},
                     {"ov9d_ms", fmt(ov9d_ms)},
                     {"ov9d_rot_deg", fmt(ov9d_rot)},
                     {"ov9d_t_mm", fmt(ov9d_t)}};
    if (!opt.no_python) {
        std::filesystem::create_directories(opt.work);
        const std::string src = opt.work + "/src.npy", dst = opt.work + "/dst.npy";
        write_points(src, c.nocs01, 0.5);
        write_points(dst, c.cam_mm, 0.0);
        const std::string out = run_python(opt, src, dst);
        if (out.empty()) {
            std::printf("python: %s failed (apt-get install python3-numpy)\n", opt.python.c_str());
            return 1;
        }
        const Json j = parse_json(out, "aligning_reference.py output");
        Mat3 R;
        for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = j["R"][k].get<double>();
        const Vec3 tt(j["t"][0].get<double>(), j["t"][1].get<double>(), j["t"][2].get<double>());
        const double py_ms = 1e3 * j["median_s"].get<double>();
        const double py_scale = j["scale"].get<double>();
        table.add({"aligning.py (Python, numpy)", fmt(py_ms), fmt(rotation_error_deg(R)),
                   fmt((tt - kTruth.t).norm()), fmt(100 * std::abs(py_scale / kTruth.s - 1)),
                   std::to_string(j["inliers"].get<int>())});
        std::printf("aligning.py: %.3f ms per instance (median of %d runs); ov9d is %.1f× faster\n",
                    py_ms, opt.python_runs, py_ms / ov9d_ms);
        fields.push_back({"python_ms", fmt(py_ms)});
        fields.push_back({"speedup", fmt(py_ms / ov9d_ms)});
        fields.push_back({"python_rot_deg", fmt(rotation_error_deg(R))});
        fields.push_back({"python_t_mm", fmt((tt - kTruth.t).norm())});
    }
    std::printf("\n");
    table.print();
    print_bench_line("nocs_fit", fields);
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    ov9d::bench::Options opt;
    CLI::App app("bench_nocs_fit: NOCS pose fitting, ov9d against aligning.py's algorithm");
    app.add_option("--points", opt.points, "correspondences")->capture_default_str();
    app.add_option("--outliers", opt.outliers, "fraction of wrong NOCS")->capture_default_str();
    app.add_option("--noise", opt.noise, "σ of the inliers' NOCS noise")->capture_default_str();
    app.add_option("--min-seconds", opt.min_seconds, "timed seconds of ov9d")
        ->capture_default_str();
    app.add_option("--python-runs", opt.python_runs, "runs of the Python fitter")
        ->capture_default_str();
    app.add_option("--python", opt.python, "a python3 with numpy")->capture_default_str();
    app.add_flag("--no-python", opt.no_python, "ov9d only");
    CLI11_PARSE(app, argc, argv);
    return ov9d::bench::run(opt);
}
