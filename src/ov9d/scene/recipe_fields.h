// What generation recipes share (scenes/README.md): ranges and colour ranges, shells, the
// camera, the render settings, and their readers on the typed JSON reader, so that the
// single-object and the multi-object recipe spell and check these keys the same way.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "ov9d/core/camera.h"
#include "ov9d/io/bop_json.h"
#include "ov9d/io/json_reader.h"

namespace ov9d {

// Uniform in [lo, hi]; lo == hi is a constant. JSON: a number or [lo, hi].
struct Range {
    double lo = 0, hi = 0;
};

// Each channel uniform in [lo[c], hi[c]]. JSON: "<key>_min" and "<key>_max" arrays of 3.
struct ColorRange {
    std::array<double, 3> lo{1, 1, 1}, hi{1, 1, 1};
};

// How a point on a shell (a radius and an elevation about a centre, azimuth uniform) is drawn.
enum class ElevationSampling {
    // BlenderProc's shell sampler: a point uniform on the annulus that the two elevation cones
    // cut from the plane one unit above the centre, so cot²(elevation) is uniform: mostly low
    // elevations (half of [5°, 89°] falls below 7.1°).
    BlenderProc,
    Area,     // area-uniform on the band of the sphere: sin(elevation) uniform
    Uniform,  // the elevation itself uniform (BlenderProc's uniform_elevation=True)
};

const char* elevation_sampling_name(ElevationSampling s);  // "blenderproc", "area", "uniform"

struct ShellRecipe {
    Range radius_mm{1000, 1500};  // uniform
    Range elevation_deg{5, 89};   // above the floor's plane, within [0, 90]
    ElevationSampling sampling = ElevationSampling::BlenderProc;
};

// The camera's intrinsics and how each image is rendered and stored.
struct ImageRecipe {
    Camera camera = ycbv_camera();  // K and size; cam_from_world is drawn per image
    int spp = 64;
    int max_depth = 4;
    double clamp_indirect = 10;  // Cycles' default "Clamp Indirect"; 0 = off (unbiased)
    // "box" (width 1, the default) or "blackman_harris" (Cycles' default, width 1.5).
    std::string pixel_filter = "box";
    double pixel_filter_width = 1;
    // Adaptive sampling (render/adaptive_sampling.h) when the threshold is above 0: pixels stop
    // once their error is below it, checked from adaptive_min_spp samples on; spp is then the
    // most a pixel takes. "pixel" error: Cycles' measure (its and BlenderProc's default
    // threshold is 0.01); "frame": the least 8-bit error for the samples (threshold in levels).
    double noise_threshold = 0;
    int adaptive_min_spp = 16;
    std::string adaptive_error = "pixel";
    double depth_scale = 0.1;  // mm per depth PNG unit
    std::string rgb = "jpg";   // "jpg" (quality 95) or "png"
    std::uint64_t seed = 0;
};

// The readers: each names the key's path in its errors (JsonReader::fail). A missing or null
// key gives `fallback`.
std::array<double, 3> read_triple(JsonReader& o, const char* key,
                                  const std::array<double, 3>& fallback);
Range read_range(JsonReader& o, const char* key, const Range& fallback);  // lo ≤ hi
// The same for a value found by other means (an array element), named `name` in messages.
Range as_range(const JsonReader& o, const Json& value, const std::string& name);
// Whole numbers within [min, max] at both ends.
Range read_integer_range(JsonReader& o, const char* key, const Range& fallback, int min, int max);
ColorRange read_color_range(JsonReader& o, const char* key, const ColorRange& fallback);
// "preset" (ycbv), or "K" with "width" and "height"; the preset at another size scales K.
Camera read_camera(JsonReader o);
// spp, max_depth, clamp_indirect, pixel_filter, adaptive_sampling, depth_scale, rgb and seed of
// `o` into `image` (not camera).
void read_render_settings(JsonReader& o, ImageRecipe* image);
// radius_mm, elevation_deg and elevation_sampling of `o`; elevations within [0, 90], above 0
// for BlenderProc's sampling.
ShellRecipe read_shell(JsonReader& o, const ShellRecipe& fallback);
void add_shell_json(const ShellRecipe& shell, Json& object);
// One of a fixed set of names: `names[i]` spells `values[i]`; anything else fails listing them.
template <class E, size_t N>
E read_choice(JsonReader& o, const char* key, E fallback, const E (&values)[N],
              const char* const (&names)[N]) {
    std::string fallback_name, expected;
    for (size_t i = 0; i < N; ++i) {
        if (values[i] == fallback) fallback_name = names[i];
        expected += (i == 0 ? "'" : i + 1 == N ? " or '" : ", '") + std::string(names[i]) + "'";
    }
    const std::string name = o.string(key, fallback_name);
    for (size_t i = 0; i < N; ++i)
        if (name == names[i]) return values[i];
    o.fail(key, "is '" + name + "', expected " + expected);
}
// A plain folder name (the split).
std::string read_split(JsonReader& o, const std::string& fallback);

void require_positive(const Range& r, JsonReader& o, const char* key);
void require_non_negative(const Range& r, JsonReader& o, const char* key);
void require_within(const Range& r, double lo, double hi, JsonReader& o, const char* key,
                    const char* unit);  // "must lie within [lo, hi] <unit>"

// A folder or file named in a recipe, absolute: relative ones are relative to the recipe
// `source`. "" stays "".
std::string resolve_recipe_folder(const std::string& folder, const std::string& source);

Json to_json(const Range& r);
Json to_json(const std::array<double, 3>& a);
// Adds "<key>_min" and "<key>_max".
void add_color_json(Json& object, const char* key, const ColorRange& c);
// {"K", "width", "height"}.
Json camera_json(const Camera& camera);
// spp … seed, as read_render_settings reads them.
void add_render_settings_json(const ImageRecipe& image, Json& object);

}  // namespace ov9d
