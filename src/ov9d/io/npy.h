// NumPy .npy arrays of floats (format versions 1–3), the form networks save predictions in.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ov9d {

struct NpyArray {
    std::vector<std::size_t> shape;
    std::vector<float> data;  // C order
};

// Little-endian float32 ('<f4') or float64 ('<f8', narrowed to float) in C order. Throws
// ov9d::Error naming `source` on a bad magic, header, dtype, Fortran order, or a data size that
// disagrees with the shape.
NpyArray parse_npy(const std::string& bytes, const std::string& source);
NpyArray read_npy(const std::string& path);

// Format 1.0, '<f4', C order; atomic. For fixtures and for tools that hand predictions around.
std::string npy_bytes(const std::vector<std::size_t>& shape, const std::vector<float>& data);
void write_npy(const std::string& path, const std::vector<std::size_t>& shape,
               const std::vector<float>& data);

}  // namespace ov9d
