// `ov9d annotate export` and `import`: the reviewed annotations out to BOP's models_info.json
// or Omni6DPose's object metadata (cutoop), and cutoop's labels in as proposals.
//
// Only a person's verdict is exported: `accepted` and `edited` files give their symmetries,
// `rejected` ones none (the proposal did not hold), and objects without a reviewed file get
// none and are listed as unreviewed, so a half-reviewed set cannot pass for a finished one.
#pragma once

#include <string>
#include <vector>

#include "ov9d/mesh/object_set.h"
#include "ov9d/symmetry/annotation_file.h"

namespace ov9d {

enum class ExportState { Exported, Rejected, Unreviewed, Missing };
const char* export_state_name(ExportState s);  // "exported", "rejected", "unreviewed", "missing"

struct ExportEntry {
    std::string name;
    int obj_id = 0;  // models_info's key: the set's order from 1, as datasets number objects
    ExportState state = ExportState::Missing;
    SymmetryClass symmetry_class = SymmetryClass::None;  // of what was written
    std::string lost;                                    // cutoop: what its label could not say
};

struct ExportReport {
    std::vector<ExportEntry> objects;  // in the set's order
    int count(ExportState s) const;
};

// models_info.json (bop_toolkit's layout: diameter, min/size, symmetries) for every object of
// `set`, extents from its mesh, symmetries from `annotations_dir`. Written atomically.
ExportReport export_models_info(const std::string& annotations_dir, const ObjectSet& set,
                                const std::string& out_path);

// Omni6DPose's object metadata ({"class_list": […], "instance_dict": {name: {…, "tag":
// {"symmetry": SymLabel}}}}), loadable by cutoop's ObjectMetaData.load_json; dimensions are
// the bbox extents in metres.
ExportReport export_cutoop(const std::string& annotations_dir, const ObjectSet& set,
                           const std::string& out_path);

struct ImportEntry {
    std::string name;
    bool written = false;
    std::string detail;  // why not written, or the label's cutoop name
};

// Every instance of a cutoop object-metadata file (or a {name: SymLabel} map) as a proposal
// in `out_dir`, status `proposed` by `by`, at `at`; files already reviewed are kept.
std::vector<ImportEntry> import_cutoop(const std::string& cutoop_path, const std::string& out_dir,
                                       const std::string& by, const std::string& at);

}  // namespace ov9d
