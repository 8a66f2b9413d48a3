cmake_minimum_required(VERSION 3.20)
project(ov9d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OV9D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OV9D_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(OV9D_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(OV9D_FUZZ)
  # libFuzzer needs clang; instrument the library for coverage so the fuzzer sees inside it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OV9D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(Qhull REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config names /usr/include/opencv4; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# Debian's BulletConfig.cmake holds broken relative include paths; pkg-config's are right.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# The library, one static target per stage (docs/conventions.md, "Stages"). A stage compiles
# against an include folder that holds only itself and the stages it declares (symbolic links
# into src/ov9d/), so including a stage above it fails to build: "No such file".
function(ov9d_stage name)
  cmake_parse_arguments(STAGE "" "" "DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(closure ${name})
  foreach(dep ${STAGE_DEPENDS})
    get_property(dep_closure GLOBAL PROPERTY OV9D_STAGE_CLOSURE_${dep})
    if(NOT dep_closure)
      message(FATAL_ERROR "stage ${name} depends on ${dep}, which is not declared before it")
    endif()
    list(APPEND closure ${dep_closure})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY OV9D_STAGE_CLOSURE_${name} ${closure})
  set(view ${CMAKE_BINARY_DIR}/stage_include/${name})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view}/ov9d)
  foreach(stage ${closure})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/ov9d/${stage} ${view}/ov9d/${stage} SYMBOLIC)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ov9d/${name}/*.cpp)
  add_library(ov9d_${name} STATIC ${sources})
  target_include_directories(ov9d_${name} PUBLIC ${view})
  target_compile_definitions(ov9d_${name} PUBLIC OV9D_VERSION="${PROJECT_VERSION}")
  list(TRANSFORM STAGE_DEPENDS PREPEND ov9d_ OUTPUT_VARIABLE dep_targets)
  target_link_libraries(ov9d_${name} PUBLIC ${dep_targets} ${STAGE_PUBLIC_LIBS}
                        PRIVATE ${STAGE_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY OV9D_STAGES ${name})
endfunction()

# In the order of the data flow: a stage may use only those before it that it names.
ov9d_stage(core PUBLIC_LIBS Eigen3::Eigen)
ov9d_stage(io DEPENDS core PUBLIC_LIBS nlohmann_json::nlohmann_json PkgConfig::OIIO
           PRIVATE_LIBS OpenEXR::OpenEXR PkgConfig::LIBDEFLATE)
# TinyGLTF before assimp: libdraco (an assimp dependency) exports a private copy of tinygltf's
# symbols with another ABI, and the dynamic linker binds to whichever library comes first.
ov9d_stage(mesh DEPENDS core io PRIVATE_LIBS TinyGLTF::TinyGLTF assimp::assimp Qhull::qhull_r)
ov9d_stage(symmetry DEPENDS core io mesh PRIVATE_LIBS TBB::tbb nanoflann::nanoflann)
ov9d_stage(scene DEPENDS core io)
ov9d_stage(physics DEPENDS core io mesh PRIVATE_LIBS PkgConfig::BULLET)
ov9d_stage(render DEPENDS core io mesh PUBLIC_LIBS embree PRIVATE_LIBS TBB::tbb)
ov9d_stage(generate DEPENDS core io mesh symmetry scene physics render PRIVATE_LIBS TBB::tbb)
ov9d_stage(check DEPENDS core io mesh PRIVATE_LIBS TBB::tbb)
ov9d_stage(estimate DEPENDS core io PRIVATE_LIBS TBB::tbb)
ov9d_stage(eval DEPENDS core io PRIVATE_LIBS TBB::tbb)
ov9d_stage(shard DEPENDS core io mesh check PRIVATE_LIBS TBB::tbb PkgConfig::LIBARCHIVE)

# Everything, for the command line, the tests, the benchmarks and the fuzzers.
get_property(OV9D_STAGES GLOBAL PROPERTY OV9D_STAGES)
list(TRANSFORM OV9D_STAGES PREPEND ov9d_ OUTPUT_VARIABLE OV9D_STAGE_TARGETS)
add_library(ov9d_lib INTERFACE)
target_link_libraries(ov9d_lib INTERFACE ${OV9D_STAGE_TARGETS} TBB::tbb)
target_include_directories(ov9d_lib INTERFACE ${PROJECT_SOURCE_DIR}/src)

# The annotation review server (cpp-httplib is seen here only) with its pages built in.
file(GLOB OV9D_PAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/annotate/pages/*)
set(OV9D_PAGES_CPP ${CMAKE_BINARY_DIR}/generated/annotate_pages.cpp)
add_custom_command(OUTPUT ${OV9D_PAGES_CPP}
  COMMAND ${CMAKE_COMMAND} -DPAGES_DIR=${PROJECT_SOURCE_DIR}/tools/annotate/pages
          -DOUT=${OV9D_PAGES_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/embed_pages.cmake
  DEPENDS ${OV9D_PAGES} ${PROJECT_SOURCE_DIR}/cmake/embed_pages.cmake
  COMMENT "Embedding the annotation pages" VERBATIM)
file(GLOB OV9D_ANNOTATE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/annotate/*.cpp)
add_library(ov9d_annotate_server STATIC ${OV9D_ANNOTATE_SOURCES} ${OV9D_PAGES_CPP})
target_include_directories(ov9d_annotate_server PUBLIC ${PROJECT_SOURCE_DIR}/tools/annotate)
target_link_libraries(ov9d_annotate_server PUBLIC ov9d_lib PRIVATE PkgConfig::HTTPLIB)

file(GLOB OV9D_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/ov9d/*.cpp)
add_executable(ov9d ${OV9D_CLI_SOURCES})
target_link_libraries(ov9d PRIVATE ov9d_lib ov9d_annotate_server CLI11::CLI11)
add_subdirectory(tools/bench)  # renderer benchmarks; option OV9D_BENCH (ON) lives there

if(OV9D_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB OV9D_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*/*.cpp)
  add_executable(ov9d_tests ${OV9D_TEST_SOURCES})
  # qhull for the physics tests' own inside test, independent of the Bullet under test.
  target_link_libraries(ov9d_tests PRIVATE ov9d_lib ov9d_annotate_server GTest::gtest
                        GTest::gtest_main Qhull::qhull_r PkgConfig::HTTPLIB)
  target_include_directories(ov9d_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(ov9d_tests PRIVATE
    OV9D_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    OV9D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OV9D_CLI="$<TARGET_FILE:ov9d>")
  add_dependencies(ov9d_tests ov9d)
  include(GoogleTest)
  gtest_discover_tests(ov9d_tests DISCOVERY_TIMEOUT 60)
  include(cmake/layering_tests.cmake)
  # The review UI end to end in headless Chromium (tests/browser/review_test.mjs). Needs
  # `PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci` at the root (make test runs it): the script's
  # `import "playwright-core"` resolves from its own folder up to the root's node_modules/.
  # Screenshots land in the build folder's artifacts/.
  add_test(NAME browser.review
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/browser/review_test.mjs
                   $<TARGET_FILE:ov9d> ${CMAKE_BINARY_DIR}/artifacts)
  set_tests_properties(browser.review PROPERTIES TIMEOUT 300 LABELS browser)
  # ov9d on a real one-node Slurm cluster that the test starts on localhost and stops again
  # (munged, slurmctld, slurmd from Debian's slurm-wlm and munge): an array job of work units
  # and its dependent merge, then a unit cancelled mid-run and resubmitted alone.
  add_test(NAME slurm.array_job
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/array_job_test.sh
                   $<TARGET_FILE:ov9d> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm.array_job PROPERTIES TIMEOUT 600 LABELS slurm SKIP_RETURN_CODE 77)
endif()

if(OV9D_FUZZ)
  file(GLOB OV9D_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
  add_custom_target(fuzz_targets)
  foreach(src ${OV9D_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ov9d_lib)
    add_dependencies(fuzz_targets ${name})
  endforeach()
endif()
