#include "ov9d/io/npy.h"

#include <cstdint>
#include <cstring>
#include <limits>

#include "ov9d/core/error.h"
#include "ov9d/io/atomic_file.h"

namespace ov9d {
namespace {

// The header is a Python dict literal: {'descr': '<f4', 'fortran_order': False, 'shape': (h, w, 3),
// } Only what numpy.save writes is accepted, parsed by hand (no Python literal parser in Debian
// C++).
class HeaderParser {
  public:
    HeaderParser(const std::string& text, const std::string& source)
        : text_(text), source_(source) {}

    void parse(std::string* descr, bool* fortran_order, std::vector<std::size_t>* shape) {
        bool have_descr = false, have_order = false, have_shape = false;
        expect('{');
        for (;;) {
            skip_space();
            if (peek() == '}') {
                ++pos_;
                break;
            }
            const std::string key = quoted();
            expect(':');
            if (key == "descr") {
                *descr = quoted();
                have_descr = true;
            } else if (key == "fortran_order") {
                *fortran_order = boolean();
                have_order = true;
            } else if (key == "shape") {
                *shape = tuple();
                have_shape = true;
            } else {
                fail("unknown header key '" + key + "'");
            }
            skip_space();
            if (peek() == ',') ++pos_;
        }
        if (!have_descr || !have_order || !have_shape)
            fail("header lacks one of 'descr', 'fortran_order', 'shape'");
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(source_, "not a valid .npy header: " + what);
    }
    char peek() const {
        if (pos_ >= text_.size()) fail("it ends early");
        return text_[pos_];
    }
    void skip_space() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
    }
    void expect(char c) {
        skip_space();
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    std::string quoted() {
        skip_space();
        const char q = peek();
        if (q != '\'' && q != '"') fail("expected a quoted string");
        const std::size_t end = text_.find(q, pos_ + 1);
        if (end == std::string::npos) fail("unterminated string");
        std::string s = text_.substr(pos_ + 1, end - pos_ - 1);
        pos_ = end + 1;
        return s;
    }
    bool boolean() {
        skip_space();
        if (text_.compare(pos_, 4, "True") == 0) {
            pos_ += 4;
            return true;
        }
        if (text_.compare(pos_, 5, "False") == 0) {
            pos_ += 5;
            return false;
        }
        fail("expected True or False");
    }
    std::vector<std::size_t> tuple() {
        std::vector<std::size_t> dims;
        expect('(');
        for (;;) {
            skip_space();
            if (peek() == ')') {
                ++pos_;
                return dims;
            }
            if (peek() < '0' || peek() > '9') fail("expected a dimension");
            std::size_t d = 0;
            while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
                if (d > (std::size_t(1) << 40)) fail("a dimension is too large");
                d = d * 10 + std::size_t(text_[pos_++] - '0');
            }
            dims.push_back(d);
            if (dims.size() > 8) fail("more than 8 dimensions");
            skip_space();
            if (peek() == ',') ++pos_;
        }
    }

    const std::string& text_;
    const std::string& source_;
    std::size_t pos_ = 0;
};

std::uint32_t little_endian(const std::string& bytes, std::size_t at, int n) {
    std::uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | std::uint8_t(bytes[at + i]);
    return v;
}

}  // namespace

NpyArray parse_npy(const std::string& bytes, const std::string& source) {
    static const char magic[] = "\x93NUMPY";
    if (bytes.size() < 10 || bytes.compare(0, 6, magic, 6) != 0)
        throw Error(source, "not a .npy file (no \\x93NUMPY magic)");
    const int major = std::uint8_t(bytes[6]);
    if (major < 1 || major > 3)
        throw Error(source, ".npy format version " + std::to_string(major) + " is not supported");
    const int len_bytes = major == 1 ? 2 : 4;
    const std::size_t header_at = 8 + len_bytes;
    if (bytes.size() < header_at) throw Error(source, "truncated .npy header");
    const std::size_t header_len = little_endian(bytes, 8, len_bytes);
    if (header_len > bytes.size() - header_at) throw Error(source, "truncated .npy header");
    const std::string header = bytes.substr(header_at, header_len);

    std::string descr;
    bool fortran_order = false;
    NpyArray array;
    HeaderParser(header, source).parse(&descr, &fortran_order, &array.shape);
    if (fortran_order)
        throw Error(source, ".npy array is in Fortran order; save np.ascontiguousarray(a)");
    int item = 0;
    if (descr == "<f4" || descr == "f4")
        item = 4;
    else if (descr == "<f8" || descr == "f8")
        item = 8;
    else
        throw Error(source, ".npy dtype '" + descr + "' is not float32/float64 little-endian");

    std::size_t count = 1;
    for (std::size_t d : array.shape) {
        if (d != 0 && count > std::numeric_limits<std::size_t>::max() / 8 / d)
            throw Error(source, ".npy shape is too large");
        count *= d;
    }
    const std::size_t data_at = header_at + header_len;
    const std::size_t have = bytes.size() - data_at;
    if (have != count * item)
        throw Error(source, ".npy data holds " + std::to_string(have) + " bytes, its shape needs " +
                                std::to_string(count * item));
    array.data.resize(count);
    const char* data = bytes.data() + data_at;
    for (std::size_t i = 0; i < count; ++i) {
        if (item == 4) {
            std::uint32_t u = little_endian(bytes, data_at + 4 * i, 4);
            std::memcpy(&array.data[i], &u, 4);
        } else {
            std::uint64_t u = 0;
            for (int b = 7; b >= 0; --b) u = (u << 8) | std::uint8_t(data[8 * i + b]);
            double d;
            std::memcpy(&d, &u, 8);
            array.data[i] = static_cast<float>(d);
        }
    }
    return array;
}

NpyArray read_npy(const std::string& path) {
    return parse_npy(read_file(path), path);
}

std::string npy_bytes(const std::vector<std::size_t>& shape, const std::vector<float>& data) {
    std::string dims;  // as Python prints a tuple: "(480, 640, 3)", "(3,)", "()"
    for (std::size_t i = 0; i < shape.size(); ++i)
        dims += (i ? ", " : "") + std::to_string(shape[i]);
    if (shape.size() == 1) dims += ",";
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
    // numpy pads the header with spaces and a newline so data starts on a 64-byte boundary.
    const std::size_t unpadded = 10 + header.size() + 1;
    header.append((64 - unpadded % 64) % 64, ' ');
    header += '\n';
    std::string out("\x93NUMPY\x01\x00", 8);
    out += char(header.size() & 0xff);
    out += char(header.size() >> 8);
    out += header;
    for (float f : data) {
        std::uint32_t u;
        std::memcpy(&u, &f, 4);
        for (int b = 0; b < 4; ++b) out += char((u >> (8 * b)) & 0xff);
    }
    return out;
}

void write_npy(const std::string& path, const std::vector<std::size_t>& shape,
               const std::vector<float>& data) {
    write_file_atomic(path, npy_bytes(shape, data));
}

}  // namespace ov9d
