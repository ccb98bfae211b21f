#include "version.hpp"

#include <nlohmann/json.hpp>

#ifndef OPTBENCH_VERSION
#define OPTBENCH_VERSION "unknown"
#endif
#ifndef OPTBENCH_SIMD_LEVEL
#define OPTBENCH_SIMD_LEVEL "unknown"
#endif
#ifndef OPTBENCH_BUILD_TYPE
#define OPTBENCH_BUILD_TYPE "unknown"
#endif

namespace optbench {
namespace detail {
// Written at build time (cmake/write_version.cmake), so it is the commit
// that was built, not the one that was configured.
extern const char* const git_commit;
}  // namespace detail

std::string version_string() { return std::string(OPTBENCH_VERSION) + "+" + detail::git_commit; }

nlohmann::json build_info() {
  std::string compiler;
#if defined(__clang__)
  compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
  compiler = "gcc " __VERSION__;
#else
  compiler = "unknown";
#endif
  return {{"version", OPTBENCH_VERSION},
          {"git_commit", detail::git_commit},
          {"compiler", compiler},
          {"build_type", OPTBENCH_BUILD_TYPE},
          // F may differ in the last bits between instruction sets (FMA).
          {"instruction_set", OPTBENCH_SIMD_LEVEL}};
}

}  // namespace optbench
