#include "ov9d/io/json_fields.h"

#include <climits>
#include <cmath>
#include <cstdint>

#include "ov9d/core/error.h"

namespace ov9d {

namespace {

// A key as JSON text, so a message stays one printable line whatever the key holds.
std::string quote_key(const std::string& key) {
    try {
        return dump_python_json(Json(key));
    } catch (const Error&) {
        return "(a key that is not UTF-8)";
    }
}

}  // namespace

std::string describe_json_type(const Json& value) {
    switch (value.type()) {
        case Json::value_t::null:
            return "null";
        case Json::value_t::boolean:
            return "a boolean";
        case Json::value_t::string:
            return "a string";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::object:
            return "an object";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float:
            return "a number";
        default:
            return "not a JSON value";
    }
}

Json to_json_array(const Mat3& m) {
    Json out = Json::array();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
    return out;
}

Json to_json_array(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

std::map<int, const Json*> id_keyed_entries(const Json& value, const std::string& source,
                                            const char* id_name) {
    if (!value.is_object())
        throw Error(source, "is " + describe_json_type(value) + ", expected an object keyed by " +
                                id_name + "s");
    std::map<int, const Json*> entries;
    std::map<int, std::string> key_of;
    for (const auto& [key, element] : value.items()) {
        long long id = 0;
        bool ok = !key.empty() && key.size() <= 10;
        for (char c : key) {
            ok = ok && c >= '0' && c <= '9';
            if (ok) id = id * 10 + (c - '0');
        }
        if (!ok || id > INT_MAX)
            throw Error(source, "key " + quote_key(key) + " is not a valid " + id_name +
                                    " (expected a non-negative integer)");
        const auto [it, inserted] = key_of.emplace(int(id), key);
        if (!inserted)
            throw Error(source, std::string(id_name) + " " + std::to_string(id) +
                                    " appears twice (keys " + quote_key(it->second) + " and " +
                                    quote_key(key) + ")");
        entries.emplace(int(id), &element);
    }
    return entries;
}

}  // namespace ov9d
