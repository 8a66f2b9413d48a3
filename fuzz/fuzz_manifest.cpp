// libFuzzer target: any bytes as objectset.json give an object set or an ov9d::Error, nothing else.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/mesh/object_set.h"

namespace {

// One folder per process, with one real mesh for manifests to point at.
const std::string& fuzz_dir() {
    static const std::string dir = [] {
        namespace fs = std::filesystem;
        fs::path d = fs::temp_directory_path() / ("ov9d_fuzz_manifest_" + std::to_string(getpid()));
        fs::create_directories(d / "a");
        std::ofstream(d / "a" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        ov9d::set_log_sink([](const std::string&) {});
        return d.string();
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz_dir() + "/objectset.json";
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        ov9d::ObjectSet set = ov9d::read_object_set_manifest(path);
        for (const ov9d::ObjectEntry& e : set.objects)
            if (e.name.empty() || (e.scale_to_mm && !(*e.scale_to_mm > 0)))
                __builtin_trap();  // invariants
    } catch (const ov9d::Error&) {
    }
    return 0;
}
