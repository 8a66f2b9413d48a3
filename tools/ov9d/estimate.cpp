// `ov9d estimate --dataset D --method pca|nocs --out predictions.json`: a 9D pose per annotated
// instance, from ground-truth masks and depth (the paper's protocol) and, for nocs, a NOCS map.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "ov9d/core/progress.h"
#include "ov9d/estimate/estimate_dataset.h"

namespace ov9d::cli {
namespace {

struct EstimateCommandOptions {
    std::string dataset;
    std::string method = "nocs";
    std::string nocs = "gt";
    std::string out;
    std::string csv;
    double noise = 0.0;
    double outliers = 0.0;
    double percentile = PcaOptions{}.percentile;
    RansacOptions ransac;
    std::uint64_t seed = 0;
    int jobs = 0;
};

// "predictions.json" → "predictions.csv".
std::string csv_beside(const std::string& json_path) {
    const std::string ext = ".json";
    if (json_path.size() > ext.size() &&
        json_path.compare(json_path.size() - ext.size(), ext.size(), ext) == 0)
        return json_path.substr(0, json_path.size() - ext.size()) + ".csv";
    return json_path + ".csv";
}

int estimate_command(const EstimateCommandOptions& opt) {
    EstimateJob job;
    job.dataset = opt.dataset;
    job.method = opt.method == "pca" ? EstimateMethod::Pca : EstimateMethod::Nocs;
    job.nocs = opt.nocs;
    job.noise_sigma = opt.noise;
    job.outlier_fraction = opt.outliers;
    job.pca.percentile = opt.percentile;
    job.ransac = opt.ransac;
    job.seed = opt.seed;
    job.threads = opt.jobs;
    std::optional<Progress> progress;
    job.on_start = [&progress](std::size_t images) {
        progress.emplace("estimate", images, "images");
    };
    job.on_image = [&progress] { progress->advance(); };
    const EstimateReport report = estimate_dataset(job);
    if (progress) progress->finish();

    write_predictions_json(opt.out, report.file);
    std::string csv = opt.csv;
    if (csv.empty() && scenes_are_numeric(report.file.predictions)) csv = csv_beside(opt.out);
    if (!csv.empty()) write_bop_results_csv(csv, report.file.predictions);

    std::string source = job.method == EstimateMethod::Pca ? "pca"
                         : job.nocs == "gt"                ? "nocs, oracle NOCS"
                                                           : "nocs, NOCS from " + job.nocs;
    if (job.noise_sigma > 0 || job.outlier_fraction > 0) {
        char corrupted[96];
        std::snprintf(corrupted, sizeof corrupted, " + noise σ %g, %g%% outliers", job.noise_sigma,
                      100 * job.outlier_fraction);
        source += corrupted;
    }
    std::printf(
        "estimate (%s): %d instances, %d posed, %d failed, in %.1f s (fitting %.2f ms "
        "per instance)\n",
        source.c_str(), report.instances, report.ok, report.instances - report.ok, report.wall_s,
        report.instances ? 1e3 * report.fit_s / report.instances : 0.0);
    // One line per reason, its first instance's text as an example.
    for (const auto& [status, count] : report.failures)
        std::printf("  %d × %s (first: %s)\n", count, fit_status_name(status),
                    report.first_failure_detail.at(status).c_str());
    std::printf("predictions: %s\n", opt.out.c_str());
    if (!csv.empty()) std::printf("BOP results: %s\n", csv.c_str());
    return 0;
}

// The names predictions.json's "status" takes for an instance without a pose.
std::string failure_names() {
    std::string names;
    for (int s = 0; s < kFitStatusCount; ++s)
        if (FitStatus(s) != FitStatus::Ok)
            names += (names.empty() ? "" : ", ") + std::string(fit_status_name(FitStatus(s)));
    return names;
}

}  // namespace

void add_estimate_command(CLI::App& app, Action* action) {
    auto opt = std::make_shared<EstimateCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "estimate",
        "Estimate the 9D pose (rotation, translation, size) of every annotated instance of a "
        "dataset from its visible mask and depth: the PCA baseline, or NOCS → Umeyama inside "
        "RANSAC with the dataset's own NOCS maps (oracle, optionally corrupted) or a network's "
        "predictions.");
    cmd->footer(
        "\nWrites predictions.json (one line per instance: R row-major cam_from_model, t and "
        "size in mm, score, status — \"ok\" or the reason there is no pose: " +
        failure_names() +
        " — and detail, the reason in words) and, when scene folders are numbers, BOP's results "
        "CSV beside it.\n\n"
        "Examples:\n"
        "  ov9d estimate --dataset /tmp/oo3d9d_single --method pca --out pca.json\n"
        "  ov9d estimate --dataset /tmp/oo3d9d_single --method nocs --nocs gt --out oracle.json\n"
        "  ov9d estimate --dataset /tmp/oo3d9d_single --nocs gt --noise 0.01 --outliers 0.3 "
        "--out noisy.json\n"
        "  ov9d estimate --dataset /tmp/oo3d9d_single --nocs net_out/ --out net.json\n"
        "      (net_out/<scene>/nocs/<im_id:06d>_<gt_index:06d>.png|.exr|.npy, full-frame)");
    cmd->add_option("--dataset", opt->dataset, "dataset root (BOP layout)")->required();
    cmd->add_option("--method", opt->method, "pca or nocs")
        ->check(CLI::IsMember({"pca", "nocs"}))
        ->capture_default_str();
    cmd->add_option("--nocs", opt->nocs,
                    "nocs method: gt (the dataset's NOCS maps) or a predictions folder")
        ->capture_default_str();
    cmd->add_option("--out", opt->out, "predictions.json to write")->required();
    cmd->add_option("--csv", opt->csv,
                    "BOP results CSV to write (default: beside --out when scenes are numeric)");
    cmd->add_option("--noise", opt->noise, "Gaussian noise σ added to the NOCS (NOCS units)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--outliers", opt->outliers,
                    "fraction of correspondences replaced by uniform NOCS values")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--inlier-threshold", opt->ransac.inlier_threshold,
                    "RANSAC inlier distance, × the diagonal of the observed points' box")
        ->check(CLI::Range(1e-6, 10.0))
        ->capture_default_str();
    cmd->add_option("--confidence", opt->ransac.confidence,
                    "RANSAC: probability of drawing an all-inlier sample")
        ->check(CLI::Range(0.5, 0.999999))
        ->capture_default_str();
    cmd->add_option("--max-iterations", opt->ransac.max_iterations, "RANSAC samples at most")
        ->check(CLI::Range(1, 1000000))
        ->capture_default_str();
    cmd->add_option("--percentile", opt->percentile,
                    "pca: box extents between percentiles p and 100 − p along each axis")
        ->check(CLI::Range(0.0, 49.0))
        ->capture_default_str();
    cmd->add_option("--seed", opt->seed, "seed of the noise and the RANSAC samples")
        ->capture_default_str();
    cmd->add_option("--jobs,-j", opt->jobs, "threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([opt, action] {
        if (opt->method == "pca" && (opt->nocs != "gt" || opt->noise > 0 || opt->outliers > 0))
            throw CLI::ValidationError("--nocs, --noise and --outliers apply to --method nocs");
        *action = [opt] { return estimate_command(*opt); };
    });
}

}  // namespace ov9d::cli
