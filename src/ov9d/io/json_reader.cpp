#include "ov9d/io/json_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <deque>
#include <map>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/json_fields.h"

namespace ov9d {

// Every object read through one top-level reader, so that finish() can check them all. Keys are
// interned (a document has few distinct keys, and a predictions file 100,000 objects).
struct JsonReader::State {
    std::string source, help;
    UnknownKeys unknown;
    std::vector<std::string> keys;  // interned key names
    struct Node {
        const Json* json;
        int parent;         // index of the enclosing object, −1 for the top
        std::uint16_t key;  // the key it sits under in its parent (or its array's key)
        int index;          // its position in that array, −1 when not an element
        std::vector<std::uint16_t> read;
    };
    std::deque<Node> nodes;

    std::uint16_t intern(const std::string& key) {
        for (size_t i = 0; i < keys.size(); ++i)
            if (keys[i] == key) return std::uint16_t(i);
        if (keys.size() >= 65535) throw Error(source, "has too many distinct keys");
        keys.push_back(key);
        return std::uint16_t(keys.size() - 1);
    }

    std::string path(size_t node) const {
        const Node& n = nodes[node];
        if (n.parent < 0) return "";
        const std::string above = path(size_t(n.parent));
        std::string here = (above.empty() ? "" : above + ".") + keys[n.key];
        if (n.index >= 0) here += "[" + std::to_string(n.index) + "]";
        return here;
    }

    bool was_read(const Node& n, const std::string& key) const {
        return std::any_of(n.read.begin(), n.read.end(),
                           [&](std::uint16_t k) { return keys[k] == key; });
    }
};

namespace {

const Json& empty_object() {
    static const Json empty = Json::object();
    return empty;
}

// Levenshtein distance, to suggest the key a typo meant.
size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string quoted_key(const std::string& key) {
    try {
        return "'" + Json(key).get<std::string>() + "'";
    } catch (const std::exception&) {
        return "(a key that is not UTF-8)";
    }
}

}  // namespace

JsonReader::JsonReader(const Json& json, std::string source, UnknownKeys unknown,
                       std::string context, std::string help)
    : json_(json), state_(std::make_shared<State>()), node_(0), context_(std::move(context)) {
    state_->source = std::move(source);
    state_->help = std::move(help);
    state_->unknown = unknown;
    state_->nodes.push_back({&json_, -1, 0, -1, {}});
}

JsonReader::JsonReader(std::shared_ptr<State> state, const Json& json, std::string path,
                       std::string context)
    : json_(json),
      state_(std::move(state)),
      node_(state_->nodes.size() - 1),
      path_(std::move(path)),
      context_(std::move(context)) {}

const std::string& JsonReader::source() const {
    return state_->source;
}

const std::string& JsonReader::context() const {
    return context_;
}

std::string JsonReader::path_of(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& what) const {
    throw Error(state_->source,
                (context_.empty() ? "" : context_ + ": ") + path_of(key) + " " + what);
}

void JsonReader::fail(const std::string& what) const {
    throw Error(state_->source, (context_.empty() ? "" : context_ + ": ") +
                                    (path_.empty() ? "" : path_ + " ") + what);
}

JsonReader& JsonReader::expect_object() {
    if (!json_.is_object()) fail("is " + describe_json_type(json_) + ", expected an object");
    return *this;
}

const Json* JsonReader::get(const std::string& key) {
    State::Node& node = state_->nodes[node_];
    const std::uint16_t id = state_->intern(key);
    if (std::find(node.read.begin(), node.read.end(), id) == node.read.end())
        node.read.push_back(id);
    if (!json_.is_object()) return nullptr;
    const auto it = json_.find(key);
    return it == json_.end() || it->is_null() ? nullptr : &*it;
}

bool JsonReader::has(const std::string& key) {
    return get(key) != nullptr;
}

const Json& JsonReader::at(const std::string& key) {
    const Json* v = get(key);
    if (!v) {
        const std::string typo = misspelling_of(key);
        throw Error(state_->source,
                    (context_.empty() ? "" : context_ + ": ") + "missing " + path_of(key) +
                        (typo.empty() ? "" : " (is '" + typo + "' meant to be it?)"));
    }
    return *v;
}

double JsonReader::as_number(const Json& value, const std::string& name) const {
    if (!value.is_number()) fail(name, "is " + describe_json_type(value) + ", expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(name, "is " + python_float_repr(x) + ", expected a finite number");
    return x;
}

int JsonReader::as_integer(const Json& value, const std::string& name) const {
    if (value.is_number_unsigned()) {
        const std::uint64_t u = value.get<std::uint64_t>();
        if (u > std::uint64_t(INT_MAX)) fail(name, "is " + std::to_string(u) + ", out of range");
        return int(u);
    }
    if (value.is_number_integer()) {
        const std::int64_t i = value.get<std::int64_t>();
        if (i > INT_MAX || i < INT_MIN) fail(name, "is " + std::to_string(i) + ", out of range");
        return int(i);
    }
    if (value.is_number_float())
        fail(name, "is " + python_float_repr(value.get<double>()) + ", expected an integer");
    fail(name, "is " + describe_json_type(value) + ", expected an integer");
}

std::vector<double> JsonReader::as_numbers(const Json& value, const std::string& name,
                                           size_t count) const {
    if (!value.is_array())
        fail(name, "is " + describe_json_type(value) + ", expected an array of " +
                       std::to_string(count) + " numbers");
    if (value.size() != count)
        fail(name,
             "has " + std::to_string(value.size()) + " numbers, expected " + std::to_string(count));
    std::vector<double> out(count);
    for (size_t i = 0; i < count; ++i)
        out[i] = as_number(value[i], name + "[" + std::to_string(i) + "]");
    return out;
}

double JsonReader::number(const std::string& key) {
    return as_number(at(key), key);
}

int JsonReader::integer(const std::string& key) {
    return as_integer(at(key), key);
}

std::string JsonReader::string(const std::string& key) {
    const Json& v = at(key);
    if (!v.is_string()) fail(key, "is " + describe_json_type(v) + ", expected a string");
    return v.get<std::string>();
}

std::vector<double> JsonReader::numbers(const std::string& key, size_t count) {
    return as_numbers(at(key), key, count);
}

std::vector<int> JsonReader::integers(const std::string& key, size_t count) {
    const Json& value = at(key);
    if (!value.is_array())
        fail(key, "is " + describe_json_type(value) + ", expected an array of " +
                      std::to_string(count) + " integers");
    if (value.size() != count)
        fail(key,
             "has " + std::to_string(value.size()) + " numbers, expected " + std::to_string(count));
    std::vector<int> out(count);
    for (size_t i = 0; i < count; ++i)
        out[i] = as_integer(value[i], key + "[" + std::to_string(i) + "]");
    return out;
}

Vec3 JsonReader::vec3(const std::string& key) {
    const std::vector<double> v = numbers(key, 3);
    return {v[0], v[1], v[2]};
}

Mat3 JsonReader::matrix3(const std::string& key) {
    const std::vector<double> v = numbers(key, 9);
    Mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = v[size_t(3 * r + c)];
    return m;
}

Mat3 JsonReader::rotation(const std::string& key, double tolerance) {
    const Mat3 R = matrix3(key);
    if (!is_rotation(R, tolerance)) fail(key, "is not a rotation matrix");
    return R;
}

double JsonReader::number(const std::string& key, double fallback) {
    const Json* v = get(key);
    return v ? as_number(*v, key) : fallback;
}

int JsonReader::integer(const std::string& key, int fallback) {
    const Json* v = get(key);
    return v ? as_integer(*v, key) : fallback;
}

std::uint64_t JsonReader::unsigned_integer(const std::string& key, std::uint64_t fallback) {
    const Json* v = get(key);
    if (!v) return fallback;
    if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0))
        fail(key, "is " +
                      (v->is_number_integer() ? std::to_string(v->get<std::int64_t>())
                       : v->is_number()       ? python_float_repr(v->get<double>())
                                              : describe_json_type(*v)) +
                      ", expected a non-negative integer");
    return v->get<std::uint64_t>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
    return has(key) ? string(key) : fallback;
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
    const Json* v = get(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "is " + describe_json_type(*v) + ", expected true or false");
    return v->get<bool>();
}

JsonReader JsonReader::child(const std::string& key) {
    const Json* v = get(key);
    const Json& value = v ? *v : empty_object();
    state_->nodes.push_back({&value, int(node_), state_->intern(key), -1, {}});
    JsonReader reader(state_, value, path_of(key), context_);
    reader.expect_object();
    return reader;
}

std::vector<JsonReader> JsonReader::elements(const std::string& key) {
    std::vector<JsonReader> out;
    const Json* v = get(key);
    if (!v) return out;
    if (!v->is_array()) fail(key, "is " + describe_json_type(*v) + ", expected an array");
    const std::uint16_t id = state_->intern(key);
    out.reserve(v->size());
    for (size_t i = 0; i < v->size(); ++i) {
        state_->nodes.push_back({&(*v)[i], int(node_), id, int(i), {}});
        out.push_back(
            JsonReader(state_, (*v)[i], path_of(key) + "[" + std::to_string(i) + "]", context_));
    }
    return out;
}

std::string JsonReader::misspelling_of(const std::string& key) const {
    if (!json_.is_object()) return "";
    const State::Node& node = state_->nodes[node_];
    std::string best_key;
    size_t best = std::max<size_t>(2, key.size() / 3) + 1;
    for (const auto& item : json_.items()) {
        if (state_->was_read(node, item.key())) continue;
        const size_t d = edit_distance(key, item.key());
        if (d < best) {
            best = d;
            best_key = item.key();
        }
    }
    return best_key;
}

Json JsonReader::unread() const {
    Json out = Json::object();
    if (!json_.is_object()) return out;
    const State::Node& node = state_->nodes[node_];
    for (const auto& item : json_.items())
        if (!state_->was_read(node, item.key())) out[item.key()] = item.value();
    return out;
}

void JsonReader::finish() const {
    if (state_->unknown == UnknownKeys::Keep) return;
    // Unknown keys in reading order; for warnings, grouped by key path without indices.
    struct Group {
        std::string first;
        int count = 0;
    };
    std::map<std::string, Group> groups;
    std::vector<std::string> group_order;
    for (size_t n = 0; n < state_->nodes.size(); ++n) {
        const State::Node& node = state_->nodes[n];
        if (!node.json->is_object()) continue;
        for (const auto& item : node.json->items()) {
            if (state_->was_read(node, item.key())) continue;
            const std::string base = state_->path(n);
            const std::string path = (base.empty() ? "" : base + ".") + item.key();
            if (state_->unknown == UnknownKeys::Error) {
                // The nearest key this object was asked for, when the typo is a small one.
                std::string suggestion;
                size_t best = std::max<size_t>(2, item.key().size() / 3) + 1;
                for (std::uint16_t k : node.read) {
                    const size_t d = edit_distance(item.key(), state_->keys[k]);
                    if (d < best) {
                        best = d;
                        suggestion = state_->keys[k];
                    }
                }
                std::string message = "unknown key " + quoted_key(path);
                if (!suggestion.empty())
                    message += " (did you mean " +
                               quoted_key((base.empty() ? "" : base + ".") + suggestion) + "?)";
                if (!state_->help.empty()) message += "; " + state_->help;
                throw Error(state_->source, (context_.empty() ? "" : context_ + ": ") + message);
            }
            std::string generic;
            for (size_t i = 0; i < path.size(); ++i) {
                if (path[i] != '[') {
                    generic += path[i];
                    continue;
                }
                generic += "[]";
                while (i < path.size() && path[i] != ']') ++i;
            }
            auto [it, inserted] = groups.try_emplace(generic);
            if (inserted) {
                it->second.first = path;
                group_order.push_back(generic);
            }
            ++it->second.count;
        }
    }
    for (const std::string& generic : group_order) {
        const Group& g = groups[generic];
        warn(state_->source, "unknown key " + quoted_key(g.first) + " ignored" +
                                 (g.count > 1 ? " (" + std::to_string(g.count) + " times)" : ""));
    }
}

}  // namespace ov9d
