// `ov9d merge`: the unit folders of one job (work_unit.h) into the dataset one process would
// have written, byte for byte: each unit's planned frames (images and records), models and
// object records copied in, then the scene files, root files and contact sheet rebuilt from
// the records as a single run builds them.
#pragma once

#include <string>
#include <vector>

namespace ov9d {

struct MergeReport {
    int units = 0;
    long long frames = 0;
    int scenes = 0;
    int objects = 0;
    bool linked = true;  // files hard-linked (same file system), else copied
};

// Throws ov9d::Error, before writing anything, naming what is wrong: a folder that is not a
// unit, units of another recipe, object set, seed or selection (naming the difference), a unit
// missing or given twice, a frame planned twice, a unit whose frames are not all rendered.
// `force` lets `out` be a folder another recipe made (as `render --force`).
MergeReport merge_units(const std::vector<std::string>& unit_dirs, const std::string& out,
                        bool force);

// The checks merge_units makes before writing, for readers that take the units in place
// (`ov9d shard --units`): returns the folders in unit order, or throws ov9d::Error as
// merge_units does.
std::vector<std::string> check_units(const std::vector<std::string>& unit_dirs);

}  // namespace ov9d
