// One typed reader for every JSON file ov9d reads (recipes, object sets, symmetry annotations,
// predictions, BOP's scene and model files). Each value is read through a getter that names it
// in errors ("lights.count is a string, expected a number or [lo, hi]"), and `finish()` reports
// every key that no getter asked for, as pbrt-v4's ParameterDictionary::ReportUnused does, so a
// misspelt key is an error naming its path, not a silent default.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

// What `finish()` does with keys nobody asked for.
enum class UnknownKeys {
    Error,  // throw, naming the first (in reading order) with its path
    Warn,   // one warning per key path, with how often it occurred; for interchange files
    Keep,   // nothing: the caller keeps them (unread()) to write them back
};

class JsonReader {
  public:
    // A reader of the document `json` (kept by reference: it must outlive the reader) from
    // `source` (a file, for messages). `context` prefixes every message ("im 12, gt 3: …");
    // `help` ends the unknown-key message ("see scenes/README.md").
    JsonReader(const Json& json, std::string source, UnknownKeys unknown = UnknownKeys::Error,
               std::string context = "", std::string help = "");

    // Throws unless the value is an object (says what it is instead).
    JsonReader& expect_object();

    // Whether the key is present and not null; marks it as read.
    bool has(const std::string& key);
    // The raw value, or null when absent or JSON null; marks it as read.
    const Json* get(const std::string& key);
    const Json& at(const std::string& key);  // throws if absent

    // Required values: throw when absent or of the wrong type.
    double number(const std::string& key);  // finite; integers accepted
    int integer(const std::string& key);    // a JSON integer that fits an int
    std::string string(const std::string& key);
    std::vector<double> numbers(const std::string& key, size_t count);
    std::vector<int> integers(const std::string& key, size_t count);
    Vec3 vec3(const std::string& key);
    Mat3 matrix3(const std::string& key);  // 9 numbers, row-major
    // A rotation within `tolerance` (‖RᵀR − I‖, det > 0): BOP files print 6–8 digits.
    Mat3 rotation(const std::string& key, double tolerance = 1e-3);

    // Optional values: the fallback when absent or null.
    double number(const std::string& key, double fallback);
    int integer(const std::string& key, int fallback);
    std::uint64_t unsigned_integer(const std::string& key, std::uint64_t fallback);
    std::string string(const std::string& key, const std::string& fallback);
    bool boolean(const std::string& key, bool fallback);

    // Type checks of values found by other means (array elements), named `name` in messages.
    double as_number(const Json& value, const std::string& name) const;
    int as_integer(const Json& value, const std::string& name) const;
    std::vector<double> as_numbers(const Json& value, const std::string& name, size_t count) const;

    // A nested object (an empty one when absent), read by the same rules; its path is
    // "<this path>.<key>".
    JsonReader child(const std::string& key);
    // Each element of an array of objects ("<key>[i]"); an error unless the value is an array.
    // Absent: none.
    std::vector<JsonReader> elements(const std::string& key);

    // A key of this object, not read, that is a small edit away from `key` (a likely typo of
    // it), or "".
    std::string misspelling_of(const std::string& key) const;
    // This object's keys that no getter asked for (UnknownKeys::Keep's way to round-trip them).
    Json unread() const;
    // Reports the unknown keys of this object and of every object read through it (children,
    // elements), by the policy given at the top. Call it once, on the top-level reader.
    void finish() const;

    // "lights.count": the key's path below the document, for messages.
    std::string path_of(const std::string& key) const;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;
    [[noreturn]] void fail(const std::string& what) const;  // about the object itself

    const std::string& source() const;
    const std::string& context() const;
    // Names the object in later messages once it is known ("object 'bottle_001'").
    void set_context(std::string context) { context_ = std::move(context); }

  private:
    struct State;
    JsonReader(std::shared_ptr<State> state, const Json& json, std::string path,
               std::string context);
    const Json& json_;
    std::shared_ptr<State> state_;
    size_t node_;  // this object's entry in state_'s list of objects read
    std::string path_, context_;
};

}  // namespace ov9d
