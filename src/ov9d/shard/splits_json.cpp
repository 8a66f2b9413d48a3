// splits.json: the Splits of splits.h, readable by a person (one held-out instance or scene a
// line) and byte-identical for the same splits.
#include <climits>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_fields.h"
#include "ov9d/io/json_reader.h"
#include "ov9d/shard/splits.h"

namespace ov9d {

namespace {

constexpr const char* kFormat = "ov9d-splits-1";
constexpr const char* kRule =
    "an image is test_unseen_category if one of its instances is of a test category, else "
    "test_unseen_instance if one of its instances is in unseen_instances, else test_unseen_view "
    "if unseen_views lists it under its scene, else train";

Json to_json(const Splits& splits) {
    Json instances = Json::array();
    for (const HeldOutInstance& instance : splits.unseen_instances) {
        Json entry = {{"obj_id", instance.obj_id}, {"category", instance.category}};
        if (!instance.name.empty()) entry["name"] = instance.name;
        instances.push_back(entry);
    }
    Json views = Json::object();
    for (const auto& [scene, im_ids] : splits.unseen_views) views[scene] = im_ids;
    Json counts = Json::object();
    for (int s = 0; s < kSplitCount; ++s)
        counts[split_name(Split(s))] = {{"images", splits.counts[std::size_t(s)].images},
                                        {"instances", splits.counts[std::size_t(s)].instances}};
    const SplitSettings& settings = splits.settings;
    return {{"format", kFormat},
            {"rule", kRule},
            {"seed", settings.seed},
            {"test_categories", settings.test_categories},
            {"absent_categories", splits.absent_categories},
            {"min_instances_for_unseen_instances", settings.min_instances},
            {"instances_per_category", settings.instances_per_category},
            {"views_per_instance", settings.views_per_instance},
            {"unseen_instances", instances},
            {"unseen_views", views},
            {"instances_short_of_views", splits.instances_short_of_views},
            {"counts", counts}};
}

// A list of strings (test_categories, absent_categories), each non-empty.
std::vector<std::string> read_strings(JsonReader& reader, const std::string& key) {
    const Json& value = reader.at(key);
    if (!value.is_array())
        reader.fail(key, "is " + describe_json_type(value) + ", expected an array of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string name = key + "[" + std::to_string(i) + "]";
        if (!value[i].is_string() || value[i].get<std::string>().empty())
            reader.fail(name, "is " + describe_json_type(value[i]) + ", expected a category name");
        out.push_back(value[i].get<std::string>());
    }
    return out;
}

// A strictly ascending list of non-negative integers (im_ids, obj_ids).
std::vector<int> read_ascending_ids(const JsonReader& reader, const Json& value,
                                    const std::string& name) {
    if (!value.is_array())
        reader.fail(name, "is " + describe_json_type(value) + ", expected an array of integers");
    std::vector<int> ids;
    for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string element = name + "[" + std::to_string(i) + "]";
        const int id = reader.as_integer(value[i], element);
        if (id < 0) reader.fail(element, "is " + std::to_string(id) + ", expected 0 or more");
        if (!ids.empty() && id <= ids.back())
            reader.fail(element, "is " + std::to_string(id) + ", not above the one before it (" +
                                     std::to_string(ids.back()) + "): the list must be ascending");
        ids.push_back(id);
    }
    return ids;
}

std::vector<HeldOutInstance> read_unseen_instances(JsonReader& reader) {
    reader.at("unseen_instances");  // required, even when empty
    std::vector<HeldOutInstance> instances;
    for (JsonReader& entry : reader.elements("unseen_instances")) {
        entry.expect_object();
        HeldOutInstance instance;
        instance.obj_id = entry.integer("obj_id");
        instance.name = entry.string("name", "");
        instance.category = entry.string("category");
        if (instance.obj_id < 0) entry.fail("obj_id", "is negative");
        if (!instances.empty() && instance.obj_id <= instances.back().obj_id)
            entry.fail("obj_id", "is not above the one before it: the list must be by obj_id");
        instances.push_back(std::move(instance));
    }
    return instances;
}

// Read as raw JSON, not through child readers: a dataset has thousands of scenes, and the
// reader interns every key it is asked for.
std::map<std::string, std::vector<int>> read_unseen_views(JsonReader& reader) {
    const Json& value = reader.at("unseen_views");
    if (!value.is_object())
        reader.fail("unseen_views",
                    "is " + describe_json_type(value) + ", expected {scene: [im_id, …]}");
    std::map<std::string, std::vector<int>> views;
    for (const auto& [scene, im_ids] : value.items()) {
        const std::string name = "unseen_views." + scene;
        if (scene.empty()) reader.fail("unseen_views", "has a scene with an empty name");
        views[scene] = read_ascending_ids(reader, im_ids, name);
        if (views[scene].empty()) reader.fail(name, "is empty: a scene without views is left out");
    }
    return views;
}

std::array<SplitCounts, kSplitCount> read_counts(JsonReader& reader) {
    reader.at("counts");
    JsonReader counts = reader.child("counts");
    for (const auto& item : reader.at("counts").items())
        if (!is_split_name(item.key()))
            counts.fail(item.key(), "is not a split name (" + split_names() + ")");
    std::array<SplitCounts, kSplitCount> out{};
    for (int s = 0; s < kSplitCount; ++s) {
        JsonReader split = counts.child(split_name(Split(s)));
        out[std::size_t(s)].images = split.integer("images");
        out[std::size_t(s)].instances = split.integer("instances");
        if (out[std::size_t(s)].images < 0 || out[std::size_t(s)].instances < 0)
            split.fail("is negative");
    }
    return out;
}

SplitSettings read_settings(JsonReader& reader) {
    SplitSettings settings;
    reader.at("seed");
    settings.seed = reader.unsigned_integer("seed", 0);
    settings.test_categories = read_strings(reader, "test_categories");
    settings.min_instances = reader.integer("min_instances_for_unseen_instances");
    settings.instances_per_category = reader.integer("instances_per_category");
    settings.views_per_instance = reader.integer("views_per_instance");
    check_split_settings(settings, reader.source());
    return settings;
}

}  // namespace

std::string dump_splits_json(const Splits& splits) {
    // Top-level keys sorted (Json objects are), each non-empty list or object one element a
    // line, so a diff of two splits shows which instances and scenes moved.
    std::string text = "{";
    bool first_key = true;
    const Json json = to_json(splits);
    for (const auto& [key, value] : json.items()) {
        text += std::string(first_key ? "" : ",") + "\n  " + dump_python_json(key) + ": ";
        first_key = false;
        if (!value.is_structured() || value.empty()) {
            text += dump_python_json(value);
            continue;
        }
        text += value.is_array() ? "[" : "{";
        bool first = true;
        for (const auto& item : value.items()) {
            text += std::string(first ? "" : ",") + "\n    ";
            first = false;
            if (value.is_object()) text += dump_python_json(item.key()) + ": ";
            text += dump_python_json(item.value());
        }
        text += value.is_array() ? "\n  ]" : "\n  }";
    }
    return text + "\n}\n";
}

void write_splits_json(const std::string& path, const Splits& splits) {
    write_file_atomic(path, dump_splits_json(splits));
}

Splits read_splits_json(const std::string& path) {
    const Json json = read_json(path);
    JsonReader reader(json, path);
    reader.expect_object();
    const std::string format = reader.string("format");
    if (format != kFormat)
        reader.fail("format", "is '" + format + "', expected '" + std::string(kFormat) + "'");
    reader.string("rule");  // for people; the rule is the code's
    Splits splits;
    splits.settings = read_settings(reader);
    splits.absent_categories = read_strings(reader, "absent_categories");
    splits.unseen_instances = read_unseen_instances(reader);
    splits.unseen_views = read_unseen_views(reader);
    splits.instances_short_of_views = read_ascending_ids(
        reader, reader.at("instances_short_of_views"), "instances_short_of_views");
    splits.counts = read_counts(reader);
    reader.finish();
    return splits;
}

}  // namespace ov9d
