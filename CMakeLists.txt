cmake_minimum_required(VERSION 3.25)
project(vochart VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VOCHART_WERROR "Treat warnings as errors" OFF)
option(VOCHART_WITH_OSMESA "Build the offscreen OpenGL space-time view" ON)
option(VOCHART_BUILD_TESTS "Build the Catch2 tests" ON)
option(VOCHART_BUILD_BENCH "Build the Google Benchmark target" ON)
option(VOCHART_FUZZ "Build the libFuzzer target (clang; see scripts/fuzz.sh)" OFF)
option(VOCHART_CHECK_HEADERS "Compile every public header on its own with the tests" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # SHA-256 of the report pages' scripts
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)

# Shared warning flags for every target of ours.
add_library(vochart_warnings INTERFACE)
target_compile_options(vochart_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${VOCHART_WERROR}>:-Werror>)

# The layer graph (cmake/layers.cmake): one library per layer, made in src/.
include(cmake/layers.cmake)
include(cmake/layer_targets.cmake)
add_subdirectory(src)

if(VOCHART_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOCHART_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(VOCHART_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# No target may reach another layer's private headers (cmake/layer_targets.cmake).
vochart_check_private_folders()
