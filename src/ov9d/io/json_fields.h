// Small helpers around parsed JSON that the typed reader (json_reader.h) and the writers share.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ov9d/core/transform.h"
#include "ov9d/io/bop_json.h"

namespace ov9d {

// "a string", "an array", "null", ...: what a message says a wrong value is.
std::string describe_json_type(const Json& value);

// Row-major 9 numbers (BOP's cam_R_m2c, predictions' R) and 3 numbers (cam_t_m2c, t, size).
Json to_json_array(const Mat3& m);
Json to_json_array(const Vec3& v);

// The entries of a top-level object keyed by ids (bop_toolkit's int im_id / obj_id keys), in
// numeric order; throws unless every key is a non-negative decimal integer, each id once.
// `id_name` is used in messages ("image id").
std::map<int, const Json*> id_keyed_entries(const Json& value, const std::string& source,
                                            const char* id_name);

}  // namespace ov9d
