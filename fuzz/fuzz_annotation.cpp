// libFuzzer target: any bytes as annotations/<name>.json give an annotation or an ov9d::Error.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/symmetry/annotation_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A folder per process; the file is named for the object the corpus annotates.
    static const std::string path = [] {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("ov9d_fuzz_annotation_" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        return (dir / "can_001.json").string();
    }();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const ov9d::SymmetryAnnotation a = ov9d::read_symmetry_annotation(path);
        for (const ov9d::ContinuousSymmetry& s : a.symmetries_continuous)
            if (!(std::abs(s.axis.norm() - 1) < 1e-6)) __builtin_trap();  // axes come unit
        // What was read writes back to a file that reads the same.
        const ov9d::Json json = ov9d::to_json(a);
        if (ov9d::to_json(ov9d::symmetry_annotation_from_json(json, path, a.name)) != json)
            __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
