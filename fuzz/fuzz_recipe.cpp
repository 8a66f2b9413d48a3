// libFuzzer target: any bytes as a single-object recipe give a recipe or an ov9d::Error, and
// a recipe that parses survives its own to_json unchanged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ov9d/core/error.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/scene/single_recipe.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const ov9d::SingleRecipe recipe =
            ov9d::parse_single_recipe(ov9d::parse_json(text, "recipe.json"), "/fuzz/recipe.json");
        if (recipe.views < 1 || !(recipe.distance.lo > 0) ||
            recipe.distance.lo > recipe.distance.hi || recipe.spp < 1 ||
            !(recipe.depth_scale > 0) || recipe.camera.width < 1)
            __builtin_trap();  // the parser's own promises
        const ov9d::Json once = ov9d::to_json(recipe);
        const ov9d::Json twice =
            ov9d::to_json(ov9d::parse_single_recipe(once, "/fuzz/recipe.json"));
        if (once != twice) __builtin_trap();
    } catch (const ov9d::Error&) {
    }
    return 0;
}
