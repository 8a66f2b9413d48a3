// Typed access to the fields of parsed JSON, with errors that say which file, which entry and
// which field is wrong ("scene_gt.json: im 12, gt 3: cam_R_m2c has 8 numbers, expected 9").
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "ov9d/io/bop_json.h"

namespace ov9d {

// "a string", "an array", "null", ...: what a message says a wrong value is.
std::string describe_json_type(const Json& value);

// The fields of one JSON object. `context` names the entry ("im 12, gt 3") and prefixes every
// message; it may be empty.
class JsonFields {
  public:
    JsonFields(const Json& object, std::string source, std::string context);

    bool has(const char* key) const { return object_.contains(key); }
    const Json& at(const char* key) const;  // throws if missing

    double number(const char* key) const;  // finite; integers accepted
    int integer(const char* key) const;    // JSON integer that fits an int
    std::vector<double> numbers(const char* key, size_t count) const;
    std::vector<int> integers(const char* key, size_t count) const;

    double as_number(const Json& value, const std::string& name) const;
    int as_integer(const Json& value, const std::string& name) const;
    std::vector<double> as_numbers(const Json& value, const std::string& name, size_t count) const;

    // The object without `known`, to keep unknown keys for writing back.
    Json extra(std::initializer_list<const char*> known) const;

    [[noreturn]] void fail(const std::string& what) const;

    const std::string& source() const { return source_; }
    const std::string& context() const { return context_; }

  private:
    const Json& object_;
    std::string source_;
    std::string context_;
};

// The entries of a top-level object keyed by ids (bop_toolkit's int im_id / obj_id keys), in
// numeric order; throws unless every key is a non-negative decimal integer, each id once.
// `id_name` is used in messages ("image id").
std::map<int, const Json*> id_keyed_entries(const Json& value, const std::string& source,
                                            const char* id_name);

}  // namespace ov9d
