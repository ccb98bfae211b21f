#pragma once
// Loading plugins (core/plugin.hpp): dlopen a shared library, check its ABI
// tag against this build's, and let it add its optimisers and problems to the
// registries. Loading the same file twice is a no-op. Plugins are loaded
// before any run starts and stay loaded for the life of the process.
#include <filesystem>
#include <string>
#include <vector>

namespace optbench {

struct LoadedPlugin {
  std::string name;            // as the plugin calls itself
  std::filesystem::path path;  // canonical path of the library
  std::vector<std::string> optimizers;
  std::vector<std::string> problems;
  std::vector<std::string> report_sections;
};

// Throws ConfigError naming `field` and the path when the file is missing, is
// not a loadable library, lacks the entry point, was built against another
// ABI, or registers a name that is already taken.
const LoadedPlugin& load_plugin(const std::filesystem::path& path,
                                const std::string& field = "--plugin");

// Every plugin loaded so far, in load order.
[[nodiscard]] std::vector<LoadedPlugin> loaded_plugins();

}  // namespace optbench
