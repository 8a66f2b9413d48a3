// libFuzzer target for the JSON side of io: arbitrary bytes through parse_json, the
// bop_toolkit-format writer and every typed BOP reader.
//
// Bad input may only raise ov9d::Error. Anything else is a bug and ends the run: a crash or
// sanitizer report, another exception escaping, or a round trip that does not hold — the
// writer's output must parse back to text that writes identically, and a file the typed
// reader accepts must write, read and write again to the same bytes.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/bop_scene.h"

namespace {

[[noreturn]] void broken(const char* what, const std::string& a, const std::string& b) {
    std::fprintf(stderr, "round trip broken (%s):\n--- first\n%s\n--- second\n%s\n", what,
                 a.c_str(), b.c_str());
    std::abort();
}

// Python's float repr must be valid JSON that reads back as the very same double.
void check_float_repr(const std::uint8_t* data, size_t size) {
    if (size < sizeof(double)) return;
    double x;
    std::memcpy(&x, data, sizeof x);
    const std::string repr = ov9d::python_float_repr(x);
    if (!std::isfinite(x)) return;
    const ov9d::Json back = ov9d::parse_json(repr, "repr");
    const double y = back.get<double>();
    if (!back.is_number_float() || std::memcmp(&x, &y, sizeof x) != 0)
        broken("python_float_repr", repr, ov9d::python_float_repr(y));
}

template <typename Parse>
void check_typed(const ov9d::Json& json, Parse parse) {
    std::string first;
    try {
        first = ov9d::dump_bop_json(ov9d::to_json(parse(json, "fuzz")));
    } catch (const ov9d::Error&) {
        return;  // rejected input: fine
    }
    // Accepted once, so what we wrote must be accepted again and write the same bytes.
    const std::string second =
        ov9d::dump_bop_json(ov9d::to_json(parse(ov9d::parse_json(first, "written"), "written")));
    if (first != second) broken("typed", first, second);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    check_float_repr(data, size);

    const std::string text(reinterpret_cast<const char*>(data), size);
    ov9d::Json json;
    try {
        json = ov9d::parse_json(text, "fuzz");
    } catch (const ov9d::Error&) {
        return 0;
    }

    // Parsed JSON is always writable (valid UTF-8, finite numbers, bounded depth).
    const std::string bop = ov9d::dump_bop_json(json);
    const std::string bop_again = ov9d::dump_bop_json(ov9d::parse_json(bop, "written"));
    if (bop != bop_again) broken("dump_bop_json", bop, bop_again);
    const std::string py = ov9d::dump_python_json(json);
    const std::string py_again = ov9d::dump_python_json(ov9d::parse_json(py, "written"));
    if (py != py_again) broken("dump_python_json", py, py_again);

    check_typed(json, ov9d::parse_camera_json);
    check_typed(json, ov9d::parse_scene_camera);
    check_typed(json, ov9d::parse_scene_gt);
    check_typed(json, ov9d::parse_scene_gt_info);
    check_typed(json, ov9d::parse_models_info);
    return 0;
}
