#pragma once
// The source tree's root for tests that read its files (suites, models,
// scripts): OPTBENCH_SOURCE_DIR, which ctest sets (tests/CMakeLists.txt),
// else the working directory.
#include <cstdlib>
#include <filesystem>

namespace optbench::testing {

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("OPTBENCH_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::current_path();
}

}  // namespace optbench::testing
