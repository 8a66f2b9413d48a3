#include "job_options.h"

#include "ov9d/core/error.h"

namespace ov9d::cli {
namespace {

// "17:18" → [17, 18); "17:" → [17, all). `option` names it in messages.
void parse_range(const std::string& option, const std::string& example, const std::string& text,
                 int* begin, int* end) {
    const auto colon = text.find(':');
    const auto number = [&](const std::string& s, int fallback) {
        if (s.empty()) return fallback;
        size_t used = 0;
        int v = -1;
        try {
            v = std::stoi(s, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != s.size() || v < 0)
            throw Error(option, "'" + text + "' is not A:B with whole numbers A < B");
        return v;
    };
    if (colon == std::string::npos)
        throw Error(option, "'" + text + "' is not A:B (e.g. " + example + ")");
    *begin = number(text.substr(0, colon), 0);
    *end = number(text.substr(colon + 1), -1);
    if (*end >= 0 && *end <= *begin)
        throw Error(option, "'" + text + "' is empty: A must be below B");
}

// The options render single and render multi share.
template <typename Options, typename Job>
void set_common(const Options& opt, Job* job) {
    if (opt.seed_given) job->recipe.seed = opt.seed;
    job->out = opt.out;
    job->annotations = opt.annotations;
    if (!opt.unit.empty()) job->unit = parse_unit_spec(opt.unit);
    job->strict = opt.strict;
    job->force = opt.force;
    if (opt.jobs < 0) throw Error("--jobs", "must be positive");
    job->threads = opt.jobs;
}

}  // namespace

void add_single_selection_options(CLI::App* cmd, SingleOptions* opt) {
    cmd->add_option("--objects", opt->objects,
                    "object set: objectset.json, a folder holding one, or an OmniObject3D tree")
        ->required();
    cmd->add_option("--recipe", opt->recipe, "recipe JSON (scenes/oo3d9d_single.json)")->required();
    cmd->add_option("--views", opt->views, "views per object (default: the recipe's)");
    cmd->add_option("--seed", opt->seed, "random seed (default: the recipe's)")
        ->each([opt](const std::string&) { opt->seed_given = true; });
    cmd->add_option("--only", opt->only, "render only these objects (names)")->delimiter(',');
    cmd->add_option("--view-range", opt->view_range,
                    "render only views A:B (A included, B not) of each object");
}

void add_multi_selection_options(CLI::App* cmd, MultiOptions* opt) {
    cmd->add_option("--objects", opt->objects, "object set (annotated)")->required();
    cmd->add_option("--recipe", opt->recipe, "recipe JSON (scenes/oo3d9d_multi.json)")->required();
    cmd->add_option("--scenes", opt->scenes, "scenes (default: the recipe's)");
    cmd->add_option("--seed", opt->seed, "random seed (default: the recipe's)")
        ->each([opt](const std::string&) { opt->seed_given = true; });
    cmd->add_option("--only-scenes", opt->only_scenes,
                    "render only scenes A:B (A included, B not)");
}

SingleDatasetJob single_job_of(const SingleOptions& opt) {
    SingleDatasetJob job;
    job.objects = opt.objects;
    job.recipe = read_single_recipe(opt.recipe);
    if (opt.views != 0) {
        if (opt.views < 1) throw Error("--views", "must be at least 1");
        job.recipe.views = opt.views;
    }
    set_common(opt, &job);
    job.only = opt.only;
    if (!opt.view_range.empty())
        parse_range("--view-range", "17:18 for view 17 alone", opt.view_range, &job.view_begin,
                    &job.view_end);
    return job;
}

MultiDatasetJob multi_job_of(const MultiOptions& opt) {
    MultiDatasetJob job;
    job.objects = opt.objects;
    job.recipe = read_multi_recipe(opt.recipe);
    if (opt.scenes != 0) {
        if (opt.scenes < 1) throw Error("--scenes", "must be at least 1");
        job.recipe.scenes = opt.scenes;
    }
    set_common(opt, &job);
    job.distractors = opt.distractors;
    if (!opt.only_scenes.empty())
        parse_range("--only-scenes", "3:4 for scene 3 alone", opt.only_scenes, &job.scene_begin,
                    &job.scene_end);
    return job;
}

}  // namespace ov9d::cli
