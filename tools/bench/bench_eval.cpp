// bench_eval: `ov9d eval` on 100,000 predictions (the target: under 10 s on 2 cores).
// A synthetic dataset on disk — 100 scenes of 1,000 images, one instance each, 10 categories of
// 5 objects, a third each non-symmetric, 2-fold and continuous-symmetric — and predictions
// off the truth by a per-category frame offset plus noise (a few degrees, ~1.5 cm, 10 % size):
// the whole evaluate() call, then its stages alone.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "bench_timing.h"
#include "ov9d/core/rng.h"
#include "ov9d/eval/evaluate.h"
#include "ov9d/io/bop_scene.h"
#include "ov9d/io/predictions.h"

namespace ov9d::bench {
namespace {

struct Options {
    int scenes = 100, images = 1000, categories = 10, objects_per_category = 5;
    int threads = 2;
    std::string work = "/tmp/ov9d_bench_eval";
    bool compat = false;
};

// One draw a statement: a call's arguments have no evaluation order.
Vec3 normal3(Rng& rng) {
    const double x = rng.normal(), y = rng.normal(), z = rng.normal();
    return {x, y, z};
}

void make_dataset(const Options& opt, const std::string& root, const std::string& pred_path) {
    namespace fs = std::filesystem;
    fs::remove_all(root);
    fs::create_directories(root + "/models");
    ModelsInfo models;
    Json objects = Json::object();
    const int n_objects = opt.categories * opt.objects_per_category;
    for (int o = 1; o <= n_objects; ++o) {
        ObjectInfo info;
        const Vec3 size(60 + 3 * o, 80 + 2 * (o % 7), 50 + o % 11);
        info.bbox_min_mm = -0.5 * size;
        info.bbox_size_mm = size;
        info.diameter_mm = size.norm();
        if (o % 3 == 1)
            info.symmetries_discrete.push_back({axis_angle(Vec3::UnitY(), M_PI), Vec3::Zero()});
        if (o % 3 == 2) info.symmetries_continuous.push_back({Vec3::UnitY(), Vec3::Zero()});
        models[o] = info;
        objects[std::to_string(o)] = {
            {"category", "cat" + std::to_string((o - 1) / opt.objects_per_category)},
            {"name", "obj" + std::to_string(o)}};
    }
    write_models_info(root + "/models/models_info.json", models);
    write_bop_json(root + "/objects.json", objects);
    PredictionsFile pred;
    pred.method = "synthetic";
    for (int s = 0; s < opt.scenes; ++s) {
        char scene[16];
        std::snprintf(scene, sizeof scene, "%06d", s);
        fs::create_directories(root + "/test/" + scene);
        SceneGt gt;
        for (int im = 0; im < opt.images; ++im) {
            Rng rng(hash_keys({std::uint64_t(s), std::uint64_t(im)}));
            SceneGtInstance g;
            g.obj_id = 1 + int(rng.below(std::uint32_t(n_objects)));
            const Vec3 axis = normal3(rng);
            g.cam_from_model.R = axis_angle(axis, M_PI * rng.uniform());
            const double tx = 200 * rng.normal(), ty = 150 * rng.normal();
            g.cam_from_model.t = Vec3(tx, ty, 900 + 300 * rng.uniform());
            gt[im] = {g};
            const int category = (g.obj_id - 1) / opt.objects_per_category;
            const RigidTransform offset{axis_angle(Vec3::UnitZ(), 0.05 * category),
                                        Vec3(5.0 * category, 0, 0)};
            const Vec3 noise_axis = normal3(rng);
            const RigidTransform noise{axis_angle(noise_axis, 0.08 * rng.normal()),
                                       normal3(rng) * 15};
            const RigidTransform p = g.cam_from_model * offset * noise;
            Prediction pr;
            pr.split = "test";
            pr.scene = scene;
            pr.im_id = im;
            pr.obj_id = g.obj_id;
            pr.fit = InstanceFit::success();
            pr.fit.score = rng.uniform();
            pr.fit.pose.R = p.R;
            pr.fit.pose.t = p.t;
            pr.fit.pose.size = models[g.obj_id].bbox_size_mm * (1 + 0.1 * rng.normal());
            pred.predictions.push_back(pr);
        }
        write_scene_gt(root + "/test/" + scene + "/scene_gt.json", gt);
    }
    write_predictions_json(pred_path, pred);
}

int run(const Options& opt) {
    const std::string root = opt.work + "/dataset", pred_path = opt.work + "/predictions.json";
    std::filesystem::create_directories(opt.work);
    make_dataset(opt, root, pred_path);
    const int n = opt.scenes * opt.images;

    EvalJob job;
    job.dataset = root;
    job.predictions = pred_path;
    job.out = opt.work + "/report";
    job.threads = opt.threads;
    Table table({"stage", "seconds", "predictions / s"});
    auto row = [&](const std::string& name, double s) {
        table.add({name, fmt(s), fmt(n / s)});
        print_bench_line(
            "eval", {{"stage", name}, {"seconds", fmt(s)}, {"predictions", std::to_string(n)}});
    };
    OthersLoad others;
    auto t0 = Clock::now();
    const EvalOutcome o = evaluate(job);
    row("evaluate (whole `ov9d eval`)", seconds_since(t0));
    std::printf(
        "%d predictions, %d categories, %d threads; mean IoU50 %.3f, 10°5cm %.3f, Rel "
        "10°5cm %.3f; others used %.0f%% of the CPUs\n",
        n, opt.categories, opt.threads, o.report.overall[1], o.report.overall[5],
        o.report.overall[8], others.percent());

    t0 = Clock::now();
    const PredictionsFile pf = read_predictions_json(pred_path);
    row("read predictions.json", seconds_since(t0));
    t0 = Clock::now();
    const EvalInput input = match_predictions(root, pf, IouKind::Oriented, opt.threads);
    row("ground truth + matching + errors (IoU)", seconds_since(t0));
    t0 = Clock::now();
    build_report(input, IouKind::Oriented, opt.threads);
    row("metrics (Abs, Rel, curves)", seconds_since(t0));
    if (opt.compat) {
        job.compat_nocs = true;
        job.out = opt.work + "/report_compat";
        t0 = Clock::now();
        evaluate(job);
        row("evaluate --compat nocs", seconds_since(t0));
    }
    std::printf("\n");
    table.print();
    return 0;
}

}  // namespace
}  // namespace ov9d::bench

int main(int argc, char** argv) {
    ov9d::bench::Options opt;
    CLI::App app("bench_eval: ov9d eval on 100,000 synthetic predictions");
    app.add_option("--scenes", opt.scenes)->capture_default_str();
    app.add_option("--images", opt.images, "images (one instance each) per scene")
        ->capture_default_str();
    app.add_option("--threads", opt.threads)->capture_default_str();
    app.add_flag("--compat", opt.compat, "also time --compat nocs");
    CLI11_PARSE(app, argc, argv);
    return ov9d::bench::run(opt);
}
