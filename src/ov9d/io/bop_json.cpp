#include "ov9d/io/bop_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"

namespace ov9d {

namespace {

// Deeper documents are rejected before parsing: nlohmann's parser is iterative, but the
// dumpers and typed readers walk the tree recursively. Python's own limit is about 1000.
constexpr int kMaxDepth = 512;

struct TextPosition {
    size_t line = 1;
    size_t column = 1;  // in bytes, as nlohmann counts
};

TextPosition position_at(const std::string& text, size_t index) {
    index = std::min(index, text.size());
    TextPosition pos;
    size_t line_start = 0;
    for (size_t i = 0; i < index; ++i)
        if (text[i] == '\n') {
            ++pos.line;
            line_start = i + 1;
        }
    pos.column = index - line_start + 1;
    return pos;
}

[[noreturn]] void fail_at(const std::string& source, const std::string& text, size_t index,
                          const std::string& what) {
    const TextPosition pos = position_at(text, index);
    throw Error(source, "invalid JSON at line " + std::to_string(pos.line) + ", column " +
                            std::to_string(pos.column) + ": " + what);
}

void check_nesting_depth(const std::string& text, const std::string& source) {
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth)
                fail_at(source, text, i,
                        "nested more than " + std::to_string(kMaxDepth) + " levels deep");
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// Where `literal` first appears outside a string, or npos: nlohmann reports a number too large
// for a double without a position.
size_t find_outside_strings(const std::string& text, const std::string& literal) {
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (text.compare(i, literal.size(), literal) == 0) {
            return i;
        }
    }
    return std::string::npos;
}

bool starts_with_at(const std::string& text, size_t index, const char* word) {
    return index < text.size() &&
           text.compare(index, std::char_traits<char>::length(word), word) == 0;
}

// nlohmann's message after its own "parse error at line L, column C: " prefix.
std::string parse_error_detail(const std::string& what) {
    const size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

// --- writing ---------------------------------------------------------------------------------

void append_hex4(std::string& out, unsigned v) {
    static const char kHex[] = "0123456789abcdef";
    out += "\\u";
    for (int shift = 12; shift >= 0; shift -= 4) out += kHex[(v >> shift) & 0xF];
}

// Decodes one UTF-8 code point at s[i], advancing i; false if the bytes are not valid UTF-8.
bool next_code_point(const std::string& s, size_t& i, std::uint32_t& cp) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    int extra;
    std::uint32_t min;
    if (b0 < 0x80) {
        cp = b0;
        ++i;
        return true;
    } else if ((b0 & 0xE0) == 0xC0) {
        cp = b0 & 0x1F, extra = 1, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
        cp = b0 & 0x0F, extra = 2, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
        cp = b0 & 0x07, extra = 3, min = 0x10000;
    } else {
        return false;
    }
    for (int k = 1; k <= extra; ++k) {
        if (i + k >= s.size() || (byte(i + k) & 0xC0) != 0x80) return false;
        cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += size_t(extra) + 1;
    return true;
}

// Python's json.dumps string with ensure_ascii: only printable ASCII stays as it is.
void append_python_string(std::string& out, const std::string& s) {
    out += '"';
    for (size_t i = 0; i < s.size();) {
        std::uint32_t cp;
        if (!next_code_point(s, i, cp)) throw Error("", "a string is not valid UTF-8");
        switch (cp) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            default:
                if (cp >= 0x20 && cp <= 0x7E) {
                    out += char(cp);
                } else if (cp < 0x10000) {
                    append_hex4(out, cp);
                } else {
                    const std::uint32_t v = cp - 0x10000;
                    append_hex4(out, 0xD800 + (v >> 10));
                    append_hex4(out, 0xDC00 + (v & 0x3FF));
                }
        }
    }
    out += '"';
}

void append_python_json(std::string& out, const Json& value, int depth) {
    if (depth > kMaxDepth)
        throw Error("", "value nested more than " + std::to_string(kMaxDepth) + " levels deep");
    switch (value.type()) {
        case Json::value_t::null:
            out += "null";
            break;
        case Json::value_t::boolean:
            out += value.get<bool>() ? "true" : "false";
            break;
        case Json::value_t::number_integer:
            out += std::to_string(value.get<std::int64_t>());
            break;
        case Json::value_t::number_unsigned:
            out += std::to_string(value.get<std::uint64_t>());
            break;
        case Json::value_t::number_float: {
            const double x = value.get<double>();
            // Python would print NaN or Infinity, which no JSON reader (ours included) accepts.
            if (!std::isfinite(x))
                throw Error("", "cannot write the non-finite number " + python_float_repr(x));
            out += python_float_repr(x);
            break;
        }
        case Json::value_t::string:
            append_python_string(out, value.get_ref<const std::string&>());
            break;
        case Json::value_t::array: {
            out += '[';
            bool first = true;
            for (const Json& element : value) {
                if (!first) out += ", ";
                first = false;
                append_python_json(out, element, depth + 1);
            }
            out += ']';
            break;
        }
        case Json::value_t::object: {
            // nlohmann's object is a std::map: keys in byte order, which for UTF-8 is Python's
            // code-point order.
            out += '{';
            bool first = true;
            for (const auto& [key, element] : value.items()) {
                if (!first) out += ", ";
                first = false;
                append_python_string(out, key);
                out += ": ";
                append_python_json(out, element, depth + 1);
            }
            out += '}';
            break;
        }
        case Json::value_t::binary:
            throw Error("", "binary values have no JSON text form");
        case Json::value_t::discarded:
            throw Error("", "cannot write a discarded JSON value");
    }
}

// The form Python's str(int) gives: bop_toolkit's int keys (im_id, obj_id) as written.
bool is_integer_key(const std::string& key) {
    const size_t digits = key.size() - (key.size() > 0 && key[0] == '-' ? 1 : 0);
    if (digits == 0) return false;
    const size_t first = key.size() - digits;
    if (!std::all_of(key.begin() + long(first), key.end(),
                     [](char c) { return c >= '0' && c <= '9'; }))
        return false;
    if (key[first] == '0') return key == "0";  // no leading zeros, no "-0"
    return true;
}

// Numeric order of two is_integer_key strings, of any length.
bool integer_key_less(const std::string& a, const std::string& b) {
    const bool neg_a = a[0] == '-', neg_b = b[0] == '-';
    if (neg_a != neg_b) return neg_a;
    const bool magnitude_less = a.size() != b.size() ? a.size() < b.size() : a.compare(b) < 0;
    const bool magnitude_greater = a.size() != b.size() ? a.size() > b.size() : a.compare(b) > 0;
    return neg_a ? magnitude_greater : magnitude_less;
}

// bop_toolkit formats top-level keys with str.format, unescaped; escape only what would
// otherwise break the file.
void append_top_level_key(std::string& out, const std::string& key) {
    const bool plain = std::none_of(key.begin(), key.end(), [](char c) {
        return c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20;
    });
    if (!plain) {
        append_python_string(out, key);
        return;
    }
    for (size_t i = 0; i < key.size();) {
        std::uint32_t cp;
        if (!next_code_point(key, i, cp)) throw Error("", "a key is not valid UTF-8");
    }
    out += '"';
    out += key;
    out += '"';
}

}  // namespace

std::string python_float_repr(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";

    // Scientific form without a precision gives the shortest digits that round-trip, which is
    // what Python's repr picks; only the layout differs.
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::scientific);
    const std::string sci(buffer, result.ptr);  // "-1.2345e+02", "5e-324"

    const size_t e_pos = sci.find('e');
    const bool negative = sci[0] == '-';
    std::string digits;
    for (size_t i = negative ? 1 : 0; i < e_pos; ++i)
        if (sci[i] != '.') digits += sci[i];
    const int exponent = std::stoi(sci.substr(e_pos + 1));

    std::string out = negative ? "-" : "";
    if (exponent >= -4 && exponent < 16) {
        if (exponent >= 0) {
            const size_t int_digits = size_t(exponent) + 1;
            if (digits.size() <= int_digits) {
                out += digits + std::string(int_digits - digits.size(), '0') + ".0";
            } else {
                out += digits.substr(0, int_digits) + "." + digits.substr(int_digits);
            }
        } else {
            out += "0." + std::string(size_t(-exponent - 1), '0') + digits;
        }
    } else {
        out += digits.substr(0, 1);
        if (digits.size() > 1) out += "." + digits.substr(1);
        const int magnitude = std::abs(exponent);
        out += exponent < 0 ? "e-" : "e+";
        if (magnitude < 10) out += '0';
        out += std::to_string(magnitude);
    }
    return out;
}

Json parse_json(const std::string& text, const std::string& source_name) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw Error(source_name, text.empty() ? "empty file" : "empty file (only white space)");
    check_nesting_depth(text, source_name);
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        // e.byte counts the bytes read, the offending one included.
        const size_t index = e.byte > 0 ? e.byte - 1 : 0;
        if (starts_with_at(text, index, "NaN") || starts_with_at(text, index, "Infinity"))
            fail_at(source_name, text, index, "NaN and Infinity are not JSON numbers");
        if (index >= text.size())
            fail_at(source_name, text, index, "truncated: " + parse_error_detail(e.what()));
        fail_at(source_name, text, index, parse_error_detail(e.what()));
    } catch (const Json::out_of_range& e) {
        // "number overflow parsing '1e400'": a float beyond double's range.
        const std::string what = e.what();
        const size_t open = what.find('\''), close = what.rfind('\'');
        if (open != std::string::npos && close > open) {
            const std::string literal = what.substr(open + 1, close - open - 1);
            const size_t index = find_outside_strings(text, literal);
            const std::string reason = "the number " + literal + " is too large for a double";
            if (index != std::string::npos) fail_at(source_name, text, index, reason);
            throw Error(source_name, "invalid JSON: " + reason);
        }
        throw Error(source_name, std::string("invalid JSON: ") + e.what());
    } catch (const Json::exception& e) {
        throw Error(source_name, std::string("invalid JSON: ") + e.what());
    }
}

Json read_json(const std::string& path) {
    return parse_json(read_file(path), path);
}

std::string dump_python_json(const Json& value) {
    std::string out;
    append_python_json(out, value, 0);
    return out;
}

std::string dump_bop_json(const Json& value) {
    std::string out;
    if (value.is_object()) {
        std::vector<std::pair<const std::string*, const Json*>> entries;
        bool integer_keys = true;
        for (const auto& [key, element] : value.items()) {
            entries.emplace_back(&key, &element);
            integer_keys = integer_keys && is_integer_key(key);
        }
        // Python sorts bop_toolkit's int keys as numbers ("2" before "10"); string keys (as in
        // camera.json) are already in code-point order.
        if (integer_keys)
            std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
                return integer_key_less(*a.first, *b.first);
            });
        out += "{\n";
        for (size_t i = 0; i < entries.size(); ++i) {
            out += "  ";
            append_top_level_key(out, *entries[i].first);
            out += ": ";
            append_python_json(out, *entries[i].second, 1);
            if (i + 1 != entries.size()) out += ',';
            out += '\n';
        }
        out += '}';
    } else if (value.is_array()) {
        out += "[\n";
        for (size_t i = 0; i < value.size(); ++i) {
            out += "  ";
            append_python_json(out, value[i], 1);
            if (i + 1 != value.size()) out += ',';
            out += '\n';
        }
        out += ']';
    } else {
        append_python_json(out, value, 0);
    }
    return out;
}

void write_bop_json(const std::string& path, const Json& value) {
    std::string text;
    try {
        text = dump_bop_json(value);
    } catch (const Error& e) {
        throw Error(path, e.reason());
    }
    write_file_atomic(path, text);
}

}  // namespace ov9d
