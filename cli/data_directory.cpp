#include "data_directory.hpp"

#include <cstdlib>
#include <system_error>

namespace optbench::cli {

std::filesystem::path data_directory() {
  if (const char* env = std::getenv("OPTBENCH_DATA_DIR"); env != nullptr && *env != '\0')
    return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/optbench";
  return exe.parent_path().parent_path() / "share" / "optbench";
}

}  // namespace optbench::cli
