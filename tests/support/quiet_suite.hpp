#pragma once
// A suite run as the report and export tests make them: quiet, one thread
// (run files are identical at any thread count; one keeps the tests light
// under ctest -j).
#include <filesystem>

#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"

namespace optbench::testing {

inline std::filesystem::path run_quiet_suite(const Suite& suite, const std::filesystem::path& dir) {
  RunnerOptions options;
  options.quiet = true;
  options.threads = 1;
  run_suite(suite, dir, options);
  return dir;
}

}  // namespace optbench::testing
