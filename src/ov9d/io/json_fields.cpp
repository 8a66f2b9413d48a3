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

JsonFields::JsonFields(const Json& object, std::string source, std::string context)
    : object_(object), source_(std::move(source)), context_(std::move(context)) {
    if (!object_.is_object()) fail("is " + describe_json_type(object_) + ", expected an object");
}

void JsonFields::fail(const std::string& what) const {
    throw Error(source_, context_.empty() ? what : context_ + ": " + what);
}

const Json& JsonFields::at(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail(std::string("missing ") + key);
    return *it;
}

double JsonFields::as_number(const Json& value, const std::string& name) const {
    if (!value.is_number()) fail(name + " is " + describe_json_type(value) + ", expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x))
        fail(name + " is " + python_float_repr(x) + ", expected a finite number");
    return x;
}

int JsonFields::as_integer(const Json& value, const std::string& name) const {
    if (value.is_number_unsigned()) {
        const std::uint64_t u = value.get<std::uint64_t>();
        if (u > std::uint64_t(INT_MAX)) fail(name + " is " + std::to_string(u) + ", out of range");
        return int(u);
    }
    if (value.is_number_integer()) {
        const std::int64_t i = value.get<std::int64_t>();
        if (i > INT_MAX || i < INT_MIN) fail(name + " is " + std::to_string(i) + ", out of range");
        return int(i);
    }
    if (value.is_number_float())
        fail(name + " is " + python_float_repr(value.get<double>()) + ", expected an integer");
    fail(name + " is " + describe_json_type(value) + ", expected an integer");
}

std::vector<double> JsonFields::as_numbers(const Json& value, const std::string& name,
                                           size_t count) const {
    if (!value.is_array())
        fail(name + " is " + describe_json_type(value) + ", expected an array of " +
             std::to_string(count) + " numbers");
    if (value.size() != count)
        fail(name + " has " + std::to_string(value.size()) + " numbers, expected " +
             std::to_string(count));
    std::vector<double> out(count);
    for (size_t i = 0; i < count; ++i)
        out[i] = as_number(value[i], name + "[" + std::to_string(i) + "]");
    return out;
}

double JsonFields::number(const char* key) const {
    return as_number(at(key), key);
}

int JsonFields::integer(const char* key) const {
    return as_integer(at(key), key);
}

std::vector<double> JsonFields::numbers(const char* key, size_t count) const {
    return as_numbers(at(key), key, count);
}

std::vector<int> JsonFields::integers(const char* key, size_t count) const {
    const Json& value = at(key);
    const std::string name = key;
    if (!value.is_array())
        fail(name + " is " + describe_json_type(value) + ", expected an array of " +
             std::to_string(count) + " integers");
    if (value.size() != count)
        fail(name + " has " + std::to_string(value.size()) + " numbers, expected " +
             std::to_string(count));
    std::vector<int> out(count);
    for (size_t i = 0; i < count; ++i)
        out[i] = as_integer(value[i], name + "[" + std::to_string(i) + "]");
    return out;
}

Json JsonFields::extra(std::initializer_list<const char*> known) const {
    Json out = object_;
    for (const char* key : known) out.erase(key);
    return out;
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
