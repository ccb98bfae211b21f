cmake_minimum_required(VERSION 3.22)
project(optbench VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the numbers this project reports are optimised-build numbers.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OPTBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OPTBENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OPTBENCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(OPTBENCH_WERROR "Treat warnings as errors" OFF)

# Instruction set of the whole build (the approach of GROMACS's GMX_SIMD):
# AUTO builds for the best of AVX-512 / AVX2+FMA that both the compiler and
# the configuring machine support, because optbench is built where it runs
# and Eigen's fixed-size kernels (the helicopter fitness) are about twice as
# fast with 256/512-bit vectors; NONE gives baseline x86-64 binaries that run
# anywhere. One level for every translation unit: mixing levels would give
# Eigen's inline templates two definitions (an ODR violation). Results are
# bit-identical across thread counts at any level, not across levels.
set(OPTBENCH_SIMD AUTO CACHE STRING "Instruction set: AUTO, AVX512, AVX2 or NONE")
set_property(CACHE OPTBENCH_SIMD PROPERTY STRINGS AUTO AVX512 AVX2 NONE)
include(cmake/simd.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.70 REQUIRED)

# Warnings on for our own targets only (not for third-party headers).
add_library(optbench_warnings INTERFACE)
target_compile_options(optbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${OPTBENCH_WERROR}>:-Werror>)
# GCC 12 warns "'__Y' may be used uninitialized" from inside its own AVX-512
# intrinsic headers (the deliberate `__m512d __Y = __Y;` idiom; a known false
# positive, gone in GCC 13), hundreds of times per Eigen translation unit.
if(OPTBENCH_SIMD_LEVEL STREQUAL AVX512 AND CMAKE_CXX_COMPILER_ID STREQUAL GNU
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(optbench_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
if(OPTBENCH_SANITIZE)
  target_compile_options(optbench_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  target_link_options(optbench_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Version string recorded in every result file: project version + git commit.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE OPTBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT OPTBENCH_GIT_COMMIT)
  set(OPTBENCH_GIT_COMMIT "unknown")
endif()

add_subdirectory(core)
add_subdirectory(optimizers)
add_subdirectory(problems)
add_subdirectory(harness)

if(OPTBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OPTBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
