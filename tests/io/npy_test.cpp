// .npy files as numpy.save writes them (format 1.0 header, padded to 64 bytes, little-endian
// data in C order), float64 and format 2.0 as well, and every malformed header refused.
#include <gtest/gtest.h>

#include <cstring>

#include "ov9d/core/error.h"
#include "ov9d/io/npy.h"

namespace ov9d {
namespace {

// numpy.save(f, np.arange(6, dtype=np.float32).reshape(1, 2, 3)), byte for byte: magic, version
// 1.0, header length 118, the dict, spaces to a 64-byte boundary, newline, data.
std::string numpy_file() {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 3), }";
    header.append(128 - 10 - header.size() - 1, ' ');
    header += '\n';
    std::string bytes("\x93NUMPY\x01\x00", 8);
    bytes += char(header.size());
    bytes += char(0);
    bytes += header;
    for (int i = 0; i < 6; ++i) {
        const float f = float(i);
        char b[4];
        std::memcpy(b, &f, 4);
        bytes.append(b, 4);
    }
    return bytes;
}

TEST(Npy, ReadsWhatNumpyWritesAndWritesTheSameBytes) {
    const std::string bytes = numpy_file();
    ASSERT_EQ(bytes.size(), 128u + 24u);
    const NpyArray a = parse_npy(bytes, "a.npy");
    EXPECT_EQ(a.shape, (std::vector<std::size_t>{1, 2, 3}));
    EXPECT_EQ(a.data, (std::vector<float>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(npy_bytes(a.shape, a.data), bytes);
}

TEST(Npy, ReadsFloat64AndFormatTwo) {
    std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }";
    header += '\n';
    std::string bytes("\x93NUMPY\x02\x00", 8);
    const std::uint32_t len = std::uint32_t(header.size());
    bytes.append(reinterpret_cast<const char*>(&len), 4);  // little-endian host
    bytes += header;
    for (double d : {0.25, -1.5}) bytes.append(reinterpret_cast<const char*>(&d), 8);
    const NpyArray a = parse_npy(bytes, "b.npy");
    EXPECT_EQ(a.shape, (std::vector<std::size_t>{2}));
    EXPECT_EQ(a.data, (std::vector<float>{0.25f, -1.5f}));
}

TEST(Npy, RefusesWhatItCannotRead) {
    const std::string good = numpy_file();
    auto with_header = [&](const std::string& dict) {
        std::string b = good;
        std::string header = dict;
        header.append(118 - header.size() - 1, ' ');
        header += '\n';
        return b.replace(10, 118, header);
    };
    struct Bad {
        std::string bytes, message;
    };
    const std::vector<Bad> bad = {
        {"", "not a .npy file"},
        {"PK\x03\x04 a zip, not npy", "not a .npy file"},
        {good.substr(0, 40), "truncated .npy header"},
        {good.substr(0, good.size() - 1), "data holds 23 bytes, its shape needs 24"},
        {with_header("{'descr': '>f4', 'fortran_order': False, 'shape': (1, 2, 3), }"),
         "dtype '>f4' is not float32/float64 little-endian"},
        {with_header("{'descr': '<i4', 'fortran_order': False, 'shape': (1, 2, 3), }"),
         "dtype '<i4'"},
        {with_header("{'descr': '<f4', 'fortran_order': True, 'shape': (1, 2, 3), }"),
         "Fortran order"},
        {with_header("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 3, }"),
         "not a valid .npy header"},
        {with_header("{'descr': '<f4', 'shape': (1, 2, 3), }"), "lacks one of"},
        {with_header("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 3), 'x': 1}"),
         "unknown header key 'x'"},
        {with_header("{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999, "
                     "99999999999999, 3), }"),
         "too large"},
    };
    for (const Bad& b : bad) {
        try {
            parse_npy(b.bytes, "p.npy");
            ADD_FAILURE() << b.message;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
            EXPECT_EQ(e.file(), "p.npy");
        }
    }
}

}  // namespace
}  // namespace ov9d
