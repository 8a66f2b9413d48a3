// Work units: a generation job cut into N parts that N processes (a Slurm job array's tasks)
// run apart, each into its own folder, so no two processes ever write one file. The job's frames
// are numbered in the order one process renders them; unit i of N takes the contiguous slice
// [⌊i·T/N⌋, ⌊(i+1)·T/N⌋) of the T frames (single-object jobs) or of the scenes (multi-object
// jobs, a scene never split), so the units are balanced to within one frame or scene and
// together hold each exactly once. `ov9d merge` assembles them into the dataset one process
// would have written.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ov9d/generate/dataset_session.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

struct UnitSpec {
    int index = 0;  // i, 0-based
    int count = 1;  // N
};

// "3/8" → {3, 8}; throws ov9d::Error (file "--unit") unless 0 ≤ i < N.
UnitSpec parse_unit_spec(const std::string& text);
std::string format_unit_spec(const UnitSpec& unit);  // "3/8"

// Unit `unit`'s slice [begin, end) of [0, total).
std::pair<long long, long long> unit_slice(long long total, const UnitSpec& unit);

// What a unit folder records of its part (<unit>/.ov9d/unit.json), for `ov9d merge` and
// `ov9d plan --unit-dirs`: which unit of how many, the job's selection (which, with run.json's
// identity, decides the partition), the frames it must hold, and its rows of the contact sheet.
struct UnitRecord {
    UnitSpec unit;
    Json job = Json::object();  // e.g. {"views": 1000, "only": [], "view_range": [0, 1000]}
    std::vector<FrameId> frames;
    std::vector<ContactSheetSource> contact_rows;
    int contact_per_row = 0;
};

std::string unit_record_path(const DatasetLayout& layout);
void write_unit_record(const DatasetLayout& layout, const UnitRecord& record);
// Throws ov9d::Error naming the file when it is missing ("not a unit folder") or malformed.
UnitRecord read_unit_record(const DatasetLayout& layout);

}  // namespace ov9d
