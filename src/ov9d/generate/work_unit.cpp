#include "ov9d/generate/work_unit.h"

#include <filesystem>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

UnitSpec parse_unit_spec(const std::string& text) {
    const auto slash = text.find('/');
    UnitSpec unit;
    size_t used_i = 0, used_n = 0;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        unit.index = std::stoi(text.substr(0, slash), &used_i);
        unit.count = std::stoi(text.substr(slash + 1), &used_n);
    } catch (const std::exception&) {
        throw Error("--unit", "'" + text + "' is not i/N (e.g. 3/8: the fourth of 8 units)");
    }
    if (used_i != slash || used_n != text.size() - slash - 1 || unit.count < 1 || unit.index < 0 ||
        unit.index >= unit.count)
        throw Error("--unit", "'" + text + "' is not i/N with 0 <= i < N");
    return unit;
}

std::string format_unit_spec(const UnitSpec& unit) {
    return std::to_string(unit.index) + "/" + std::to_string(unit.count);
}

std::pair<long long, long long> unit_slice(long long total, const UnitSpec& unit) {
    return {total * unit.index / unit.count, total * (unit.index + 1) / unit.count};
}

std::string unit_record_path(const DatasetLayout& layout) {
    return (std::filesystem::path(layout.state_dir()) / "unit.json").string();
}

namespace {

Json frame_json(const FrameId& f) {
    return Json::array({f.split, f.scene, f.im_id});
}

FrameId frame_from_json(const JsonReader& reader, const Json& j, const std::string& what) {
    if (!j.is_array() || j.size() != 3 || !j[0].is_string() || !j[1].is_string() ||
        !j[2].is_number_integer())
        reader.fail(what + " must be [split, scene, im_id]");
    return {j[0].get<std::string>(), j[1].get<std::string>(), j[2].get<int>()};
}

}  // namespace

void write_unit_record(const DatasetLayout& layout, const UnitRecord& r) {
    Json frames = Json::array(), rows = Json::array();
    for (const FrameId& f : r.frames) frames.push_back(frame_json(f));
    for (const ContactSheetSource& row : r.contact_rows) {
        Json row_frames = Json::array();
        for (const FrameId& f : row.frames) row_frames.push_back(frame_json(f));
        rows.push_back({{"label", row.label}, {"frames", row_frames}});
    }
    const Json json = {{"unit", r.unit.index}, {"units", r.unit.count},
                       {"job", r.job},         {"frames", frames},
                       {"contact_rows", rows}, {"contact_per_row", r.contact_per_row}};
    make_folders(layout.state_dir());
    write_file_atomic(unit_record_path(layout), json.dump() + "\n");
}

UnitRecord read_unit_record(const DatasetLayout& layout) {
    const std::string path = unit_record_path(layout);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(layout.root,
                    "is not a unit folder (no .ov9d/unit.json): render it with "
                    "--unit i/N first");
    const Json json = read_json(path);
    JsonReader reader(json, path);
    reader.expect_object();
    UnitRecord r;
    r.unit.index = reader.integer("unit");
    r.unit.count = reader.integer("units");
    if (r.unit.count < 1 || r.unit.index < 0 || r.unit.index >= r.unit.count)
        reader.fail("unit", "must be in 0 … units−1");
    r.job = reader.at("job");
    for (const Json& f : reader.at("frames"))
        r.frames.push_back(frame_from_json(reader, f, "frames[]"));
    for (JsonReader row : reader.elements("contact_rows")) {
        ContactSheetSource source;
        source.label = row.string("label");
        for (const Json& f : row.at("frames"))
            source.frames.push_back(frame_from_json(reader, f, "contact_rows[].frames[]"));
        r.contact_rows.push_back(std::move(source));
    }
    r.contact_per_row = reader.integer("contact_per_row");
    reader.finish();
    return r;
}

}  // namespace ov9d
