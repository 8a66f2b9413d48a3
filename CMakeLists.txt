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
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config names /usr/include/opencv4; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

file(GLOB OV9D_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ov9d/*/*.cpp)
add_library(ov9d_lib STATIC ${OV9D_LIB_SOURCES})
set_target_properties(ov9d_lib PROPERTIES OUTPUT_NAME ov9d)
target_include_directories(ov9d_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(ov9d_lib PUBLIC OV9D_VERSION="${PROJECT_VERSION}")
# TinyGLTF first: libdraco (an assimp dependency) exports a private copy of tinygltf's symbols
# with another ABI, and the dynamic linker binds to whichever library comes first.
target_link_libraries(ov9d_lib PUBLIC
  TinyGLTF::TinyGLTF Eigen3::Eigen nlohmann_json::nlohmann_json embree assimp::assimp
  TBB::tbb OpenEXR::OpenEXR PkgConfig::OIIO Qhull::qhull_r)

file(GLOB OV9D_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/ov9d/*.cpp)
add_executable(ov9d ${OV9D_CLI_SOURCES})
target_link_libraries(ov9d PRIVATE ov9d_lib CLI11::CLI11)
add_subdirectory(tools/bench)  # renderer benchmarks; option OV9D_BENCH (ON) lives there

if(OV9D_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB OV9D_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*/*.cpp)
  add_executable(ov9d_tests ${OV9D_TEST_SOURCES})
  target_link_libraries(ov9d_tests PRIVATE ov9d_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(ov9d_tests PRIVATE
    OV9D_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    OV9D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OV9D_CLI="$<TARGET_FILE:ov9d>")
  add_dependencies(ov9d_tests ov9d)
  include(GoogleTest)
  gtest_discover_tests(ov9d_tests DISCOVERY_TIMEOUT 60)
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
