// The options that define a generation job, shared by `render single|multi` (which render it)
// and `plan single|multi` (which print how `--unit i/N` cuts it), so both read them alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ov9d/generate/multi_dataset.h"
#include "ov9d/generate/single_dataset.h"

namespace ov9d::cli {

struct SingleOptions {
    std::string objects, recipe, out, annotations;
    int views = 0;  // 0: the recipe's
    std::uint64_t seed = 0;
    bool seed_given = false;
    int jobs = 0;
    std::vector<std::string> only;
    std::string view_range, unit;
    bool strict = false, force = false;
};

struct MultiOptions {
    std::string objects, recipe, out, annotations, distractors, only_scenes, unit;
    int scenes = 0;  // 0: the recipe's
    std::uint64_t seed = 0;
    bool seed_given = false;
    int jobs = 0;
    bool strict = false, force = false;
};

// The options that select the frames (objects, recipe, views, seed, --only, --view-range);
// `render` adds its own (--out, --unit, --jobs, …).
void add_single_selection_options(CLI::App* cmd, SingleOptions* opt);
void add_multi_selection_options(CLI::App* cmd, MultiOptions* opt);

// The job the options describe; throws ov9d::Error naming the option at fault.
SingleDatasetJob single_job_of(const SingleOptions& opt);
MultiDatasetJob multi_job_of(const MultiOptions& opt);

}  // namespace ov9d::cli
