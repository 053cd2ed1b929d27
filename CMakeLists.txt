# skyrender: a batch renderer of daylight skies and aerial perspective for flight simulation.
# The pipeline reads top-down in the folders:
#   config -> scene -> (bake/load LUT) -> ray cast -> shade -> write
cmake_minimum_required(VERSION 3.25)
project(skyrender VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SKYRENDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKYRENDER_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)

# Warnings apply to our targets only (dependency headers are SYSTEM includes).
add_library(skyrender_warnings INTERFACE)
target_compile_options(skyrender_warnings INTERFACE -Wall -Wextra)
# GCC 12's -Wrestrict reports false positives inside libstdc++ for `"literal" + std::string`
# (GCC bug 105651, fixed in GCC 13); it warns about the library's code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(skyrender_warnings INTERFACE -Wno-restrict)
endif()
# The models' per-pixel kernels run on eight float lanes with AVX2 (FloatV = Float8,
# core/common/float_lanes.h), on four with SSE2 otherwise; the answers are the same bits either way.
# On by default when the build machine has AVX2 (the binary is then for machines that have it: the
# CLI refuses to start on one that does not). Only the kernels' sources get -mavx2
# (SKYRENDER_KERNEL_OPTIONS): the whole program with -mavx2 shaded 10-15 % slower in measurement
# (docs/performance.md), the double-precision lighting code being worse for it.
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" SKYRENDER_HOST_HAS_AVX2)
option(SKYRENDER_AVX2 "Eight-lane AVX2 model kernels (default: on if the build machine has AVX2)" ${SKYRENDER_HOST_HAS_AVX2})
set(SKYRENDER_KERNEL_OPTIONS "")
if(SKYRENDER_AVX2)
  set(SKYRENDER_KERNEL_OPTIONS -mavx2)
endif()

if(SKYRENDER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (Debian 12 packages; see README) -------------------------------------------
find_package(Threads REQUIRED)
find_package(TBB 2021 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(yaml-cpp 0.7 CONFIG REQUIRED)
find_package(embree 3.13 CONFIG REQUIRED)
find_package(Ceres 2.1 CONFIG REQUIRED)
find_package(GTest 1.12 CONFIG REQUIRED)
if(SKYRENDER_BENCHMARKS)
  find_package(benchmark 1.7 CONFIG REQUIRED)
endif()
find_package(OpenImageIO 2.4 CONFIG REQUIRED)

# Debian bug 1: the OIIO target lists OpenCV's include/opencv4 directory, which no installed
# package provides ("Imported target includes non-existent path" at generate time).
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_dirs OpenImageIO::OpenImageIO ${_prop})
  if(_dirs)
    list(FILTER _dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_dirs}")
  endif()
endforeach()

# Debian bug 2: OpenColorIO 2.1's CMake config sits in share/cmake/ (never found) and computes a
# wrong prefix when pointed at; pkg-config works. Keep the CONFIG attempt for other systems.
# libdeflate (Debian libdeflate-dev): the PNGs' and EXRs' deflate at the scenes' levels 2-9 (2x
# faster than zlib at level 1 and smaller files), the streams' Adler-32, and the tests' inflater
# (docs/performance.md, "Writing").
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET GLOBAL libdeflate>=1.10)
find_package(OpenColorIO 2.1 CONFIG QUIET)
if(NOT OpenColorIO_FOUND)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET GLOBAL OpenColorIO>=2.1)
  add_library(OpenColorIO::OpenColorIO ALIAS PkgConfig::OCIO)
endif()

# The source root is the include root: #include "core/sky/atmosphere_model.h".
include_directories(${PROJECT_SOURCE_DIR})
# Data files (configs/) are found relative to the executable's source tree at build time only
# for tests; the executable embeds what it needs (default scene, OCIO config, shipped LUT path).
add_compile_definitions(SKYRENDER_VERSION="${PROJECT_VERSION}")

enable_testing()

# One disk cache of model tables (the reference solver's and `precomputed`'s) for the tests that use
# the full-resolution tables of an atmosphere (tests/CMakeLists.txt). It holds tables of this
# build's code: a library that decides their values calls skyrender_clears_test_model_cache, and
# when it is rebuilt the cache goes, so that no test reads tables of older code (whose solver
# version may not have been bumped).
set(SKYRENDER_TEST_MODEL_CACHE ${CMAKE_BINARY_DIR}/tests/model-cache)  # XDG_CACHE_HOME of the tests' runs of the executable
set(SKYRENDER_TEST_TABLE_DIR ${SKYRENDER_TEST_MODEL_CACHE}/skyrender)  # where those runs keep tables: the in-process tests' cache_dir
function(skyrender_clears_test_model_cache target)
  add_custom_command(TARGET ${target} POST_BUILD COMMAND ${CMAKE_COMMAND} -E rm -rf ${SKYRENDER_TEST_MODEL_CACHE} VERBATIM)
endfunction()

add_subdirectory(core)
add_subdirectory(raytrace)
add_subdirectory(cli)
add_subdirectory(tests)
if(SKYRENDER_BENCHMARKS)
  add_subdirectory(bench)
endif()
