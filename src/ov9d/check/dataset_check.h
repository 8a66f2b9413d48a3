// `ov9d check`: verifies a BOP dataset, ours or another's — files present and decodable, sizes,
// masks against depth and scene_gt_info (bop_toolkit's calc_gt_info definitions), poses, NOCS
// against the back-projected depth, models_info against the models.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ov9d/check/finding.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

struct CheckOptions {
    bool models = true;  // load every models/obj_XXXXXX.ply and compare with models_info.json
    // Sensor depth has holes where the object is visible (bop_toolkit's bop19 visibility counts
    // them as visible); then zero depth under mask_visib is a warning, not an error.
    bool allow_depth_holes = false;
    // Progress: on_phase(unit, total) before each phase ("models", "images"), on_item() after
    // each item, from any thread.
    std::function<void(const char* unit, std::size_t total)> on_phase;
    std::function<void()> on_item;
};

struct CheckReport {
    std::string root;
    int scenes = 0;
    int images = 0;             // images whose files were checked
    int instances = 0;          // gt instances of those images
    int models = 0;             // PLY models loaded and compared
    long long nocs_pixels = 0;  // pixels whose NOCS was compared with the depth
    int errors = 0, warnings = 0, infos = 0;
    std::vector<Finding> findings;  // sorted by finding_less

    bool ok() const { return errors == 0; }
};

// Checks the dataset at `root`. Every problem with a file is a finding, never an exception:
// only a root that is missing or holds no scene throws ov9d::Error. Images are checked in
// parallel (oneTBB); the report does not depend on the thread count.
CheckReport check_dataset(const std::string& root, const CheckOptions& options = {});

// (severity, check) → how many findings limit_findings left out.
using OmittedFindings = std::map<std::pair<Severity, std::string>, int>;

// Findings in report order, at most `max_per_check` of each severity and check (0 = all); the
// rest are counted in *omitted when it is given.
std::vector<const Finding*> limit_findings(const CheckReport& report, int max_per_check,
                                           OmittedFindings* omitted = nullptr);

// "checked 2 scenes, 40 images, 75 instances, 1 model, 61234 NOCS pixels: 1 error, 0 warnings".
std::string summary_line(const CheckReport& report);

// {"dataset", "ok", "scenes", "images", "instances", "models", "nocs_pixels", "errors",
//  "warnings", "infos", "findings": [{severity, check, file, scene, im_id, gt_index, message}],
//  "omitted": [{severity, check, count}]}; im_id / gt_index are null when not about one image /
//  instance.
Json to_json(const CheckReport& report, int max_per_check = 0);

}  // namespace ov9d
