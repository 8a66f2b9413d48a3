// libFuzzer target: any bytes as a multi-object recipe give a recipe or an ov9d::Error, and a
// recipe that parses survives its own to_json unchanged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/scene/multi_recipe.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const ov9d::MultiRecipe recipe =
            ov9d::parse_multi_recipe(ov9d::parse_json(text, "multi.json"), "/fuzz/multi.json");
        if (recipe.scenes < 1 || recipe.captures.count < 1 ||
            recipe.images_per_folder % recipe.captures.count != 0 || recipe.objects.count.lo < 1 ||
            recipe.objects.count.lo > recipe.objects.count.hi ||
            recipe.room.procedural.kinds.empty() || !(recipe.captures.shell.radius_mm.lo > 0))
            __builtin_trap();  // the parser's own promises
        const ov9d::Json once = ov9d::to_json(recipe);
        const ov9d::Json twice = ov9d::to_json(ov9d::parse_multi_recipe(once, "/fuzz/multi.json"));
        if (once != twice) __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
