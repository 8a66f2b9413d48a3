// JSON the way bop_toolkit writes it (`inout.save_json`): a top-level object or array with one
// entry per line, keys sorted (numerically when they are all integers, as bop_toolkit's int keys),
// values as Python's json.dumps(sort_keys=True) prints them (", " and ": " separators, floats in
// Python's shortest repr, non-ASCII escaped), no newline at the end.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ov9d {

using Json = nlohmann::json;

// Parses a file; throws ov9d::Error naming the file, with line and column, on broken or
// truncated JSON, NaN/Infinity, a number beyond double's range, nesting deeper than 512 levels,
// or a file that cannot be read. Integers and floats stay apart ("1" vs "1.0"); an integer
// beyond 64 bits becomes a float (Python would keep it exact).
Json read_json(const std::string& path);
Json parse_json(const std::string& text, const std::string& source_name);

// Python json.dumps(value, sort_keys=True) of one value.
std::string dump_python_json(const Json& value);
// bop_toolkit save_json's whole-file text. Top-level keys sort numerically when all are
// integers (Python's str(int) form), else by code point, and are written unescaped as
// bop_toolkit does — except that a key with '"', '\\' or a control character is escaped, where
// bop_toolkit would write broken JSON. Nested objects sort by code point (json.dumps).
// Throws ov9d::Error (file "") on non-finite numbers, invalid UTF-8 or binary values.
std::string dump_bop_json(const Json& value);
// dump_bop_json, written atomically.
void write_bop_json(const std::string& path, const Json& value);

// Python's repr() of a float (shortest round-trip digits; exponent form below 1e-4 and from 1e16).
std::string python_float_repr(double x);

}  // namespace ov9d
