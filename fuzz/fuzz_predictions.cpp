// libFuzzer target: any bytes as predictions.json give predictions or an ov9d::Error, and what
// parses survives a write and a read unchanged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/core/log.h"
#include "ov9d/io/predictions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Unknown keys are warned about: quiet, or the log drowns the fuzzer's own output.
    static const bool quiet = (ov9d::set_log_sink([](const std::string&) {}), true);
    (void)quiet;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const ov9d::PredictionsFile f =
            ov9d::parse_predictions_json(ov9d::parse_json(text, "fuzz.json"), "fuzz.json");
        const std::string once = ov9d::predictions_json_text(f);
        const ov9d::PredictionsFile back =
            ov9d::parse_predictions_json(ov9d::parse_json(once, "back.json"), "back.json");
        if (ov9d::predictions_json_text(back) != once) __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
