# Precompiled headers (OPTBENCH_PCH, on by default with GCC): the headers that
# nearly every translation unit parses (nlohmann/json, Eigen/Core, the common
# standard headers; GoogleTest for the tests) are compiled once and loaded by
# every translation unit instead of being parsed again (results/build.md).
#
# A GCC precompiled header is only used by compiles with the same
# position-independence setting (-fPIC for libraries and modules, -fPIE for
# executables), so there are two: optbench_core's, reused by every library,
# object library and module of the project, and bbob_tests's (with
# GoogleTest), reused by every test executable. The optbench executable
# compiles without one (its translation units are two unity batches), and so
# does the Python module (Python.h must come before the standard headers,
# which a precompiled header would include first). Compiles
# that could not use a precompiled header would warn (-Winvalid-pch, which
# CMake adds) and parse the headers instead.
#
# With ccache, CMake's precompiled headers need ccache's "pch_defines" and
# "time_macros" sloppiness (set in the launcher by the top-level
# CMakeLists.txt); CMake includes the header with -include, so GCC needs no
# -fpch-preprocess. On by default with GCC and clang (the sanitizer stage,
# scripts/sanitize.sh). Clang, like GCC, needs one header per
# position-independence setting; it refuses a header whose own command-line
# macros a compile lacks or defines differently, but accepts macros the header
# did not see: the two hosts, optbench_core and bbob_tests, define none, so
# every library and test executable, with its own definitions, can use them.
# CMake precompiles with -fpch-instantiate-templates: the templates the
# headers use are instantiated once, in the header. With clang the headers
# are written without a time stamp (-fno-pch-timestamp), as ccache requires
# to cache the compiles that use them.
set(_optbench_pch_default OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  set(_optbench_pch_default ON)
endif()
option(OPTBENCH_PCH "Precompiled headers for the common heavy headers" ${_optbench_pch_default})

set(OPTBENCH_PCH_HEADERS
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits> <map> <memory>
  <optional> <sstream> <stdexcept> <string> <vector>
  <Eigen/Core> <nlohmann/json.hpp>)

# Every target defined in directory `dir` and below (also used by
# python/CMakeLists.txt).
function(optbench_targets_below dir out)
  get_property(found DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    optbench_targets_below(${sub} more)
    list(APPEND found ${more})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# Called at the end of the top-level CMakeLists.txt, when every target exists.
function(optbench_precompile_headers)
  if(NOT OPTBENCH_PCH)
    return()
  endif()
  target_precompile_headers(optbench_core PRIVATE ${OPTBENCH_PCH_HEADERS})
  set(test_host "")
  if(TARGET bbob_tests)
    set(test_host bbob_tests)
    target_precompile_headers(${test_host} PRIVATE ${OPTBENCH_PCH_HEADERS} <gtest/gtest.h>)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL Clang)
    foreach(host optbench_core ${test_host})
      target_compile_options(${host} PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
    endforeach()
  endif()
  optbench_targets_below(${PROJECT_SOURCE_DIR} targets)
  foreach(target IN LISTS targets)
    if(target MATCHES "^(optbench_core|_optbench)$" OR target STREQUAL test_host)
      continue()
    endif()
    get_target_property(type ${target} TYPE)
    get_target_property(sources ${target} SOURCES)
    if(NOT sources)
      continue()
    endif()
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      target_precompile_headers(${target} REUSE_FROM optbench_core)
    elseif(type STREQUAL EXECUTABLE AND test_host)
      get_target_property(dir ${target} SOURCE_DIR)
      if(dir MATCHES "/tests(/|$)")
        target_precompile_headers(${target} REUSE_FROM ${test_host})
      endif()
    endif()
  endforeach()
endfunction()
