# Renderer benchmarks (tools/bench/README.md). Built with the rest; run by tools/bench/run_all.sh.
option(OV9D_BENCH "Build the renderer benchmarks" ON)
if(NOT OV9D_BENCH)
  return()
endif()

# What the benchmarks share: timing and tables, the cycles_frame.py scene, the ray loops.
add_library(ov9d_bench_common STATIC
  bench_timing.cpp cycles_frame_scene.cpp ray_ceiling.cpp flat_scene.cpp srgb8_image.cpp
  cycles_runner.cpp cycles_scene_export.cpp blender_process.cpp equal_quality.cpp synthetic_mesh.cpp
  recipe_frame_bench.cpp adaptive_comparison.cpp)
target_link_libraries(ov9d_bench_common PUBLIC ov9d_lib CLI11::CLI11)
target_compile_definitions(ov9d_bench_common PUBLIC OV9D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(name bench_gt bench_rgb bench_memory bench_frame bench_nocs_fit bench_eval bench_physics
    bench_multi_frame bench_single_frame bench_propose)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ov9d_bench_common)
endforeach()

# The proposal benchmark builds its meshes with the tests' procedural shapes.
target_sources(bench_propose PRIVATE ${PROJECT_SOURCE_DIR}/tests/symmetry/procedural_meshes.cpp)
target_include_directories(bench_propose PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The shard-writing benchmark runs the command line as a child process (peak memory).
add_executable(bench_shard bench_shard.cpp)
target_link_libraries(bench_shard PRIVATE ov9d_bench_common)
target_compile_definitions(bench_shard PRIVATE OV9D_CLI="$<TARGET_FILE:ov9d>")
add_dependencies(bench_shard ov9d)
