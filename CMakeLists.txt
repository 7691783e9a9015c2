# splinelab: an interactive editor for spline curves. Layers link one way: curves <- io, curves (and scene)
# <- render, platform <- app; only app sees them all. Each target has its own include root (IncludeRoot.cmake),
# so a header of a target that is not linked cannot be included.
cmake_minimum_required(VERSION 3.25)
project(splinelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SPLINELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPLINELAB_BENCH "Build the benchmarks in bench/" ON)
option(SPLINELAB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SPLINELAB_WERROR "Fail the build on any compiler warning (CI builds with it)" OFF)

if(SPLINELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(SPLINELAB_WERROR)
  # CI builds Release (-O3) with it. There GCC 12 takes a short literal prepended to a temporary string
  # (`"P" + std::to_string(k)`) for an overlapping memcpy (-Wrestrict; its own false positive, GCC PR105329), so the
  # code prepends a character (`'P' + std::to_string(k)`) or appends instead.
  add_compile_options(-Werror)
endif()

if(SPLINELAB_FUZZ)
  # libFuzzer instruments the code it explores; the fuzz targets link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)

include(cmake/IncludeRoot.cmake)
include(cmake/TestSeams.cmake)
enable_testing()

if(SPLINELAB_FUZZ)
  # A fuzzing build needs only the layers a document and an edit pass through (the editor's logic without its
  # window: platform is configured for the window library's sake, never built).
  add_subdirectory(src/curves)
  add_subdirectory(src/scene)
  add_subdirectory(src/io)
  add_subdirectory(src/render)
  add_subdirectory(src/platform)
  add_subdirectory(src/app/editor)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(src/curves)
add_subdirectory(src/scene)
add_subdirectory(src/io)
add_subdirectory(src/render)
add_subdirectory(src/platform)
add_subdirectory(src/app)
add_subdirectory(data)
add_subdirectory(tests)
if(SPLINELAB_BENCH)
  add_subdirectory(bench)
endif()
