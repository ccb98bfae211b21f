#include "plugin.hpp"

#include <dlfcn.h>

#include <mutex>

#include "../core/errors.hpp"
#include "../core/plugin.hpp"
#include "../optimizers/registry.hpp"
#include "../problems/registry.hpp"
#include "../problems/report_sections.hpp"
#include "elf_check.hpp"

namespace optbench {
namespace {

std::mutex& plugins_mutex() {
  static std::mutex m;
  return m;
}
std::vector<LoadedPlugin>& plugins() {
  static std::vector<LoadedPlugin> loaded;
  return loaded;
}

std::string describe(const PluginAbiTag& t) {
  return "optbench ABI " + std::to_string(t.optbench_abi) + ", C++11 ABI " +
         std::to_string(t.cxx11_abi) + ", sizes " + std::to_string(t.registry_entry_size) + "/" +
         std::to_string(t.evaluator_size) + "/" + std::to_string(t.parameters_size) +
         ", Eigen alignment " + std::to_string(t.eigen_max_align_bytes) + " bytes";
}

class Host final : public PluginHost {
 public:
  explicit Host(LoadedPlugin& plugin) : plugin_(plugin) {}
  void add_optimizer(RegistryEntry<Optimizer> entry) override {
    entry.origin = "plugin " + plugin_.name + " (" + plugin_.path.string() + ")";
    const std::string name = entry.name;
    register_optimizer(std::move(entry));
    plugin_.optimizers.push_back(name);
  }
  void add_problem(RegistryEntry<Problem> entry) override {
    entry.origin = "plugin " + plugin_.name + " (" + plugin_.path.string() + ")";
    const std::string name = entry.name;
    register_problem(std::move(entry));
    plugin_.problems.push_back(name);
  }
  void add_report_section(ReportSection section) override {
    const std::string name = section.name;
    register_report_section(std::move(section));
    plugin_.report_sections.push_back(name);
  }

 private:
  LoadedPlugin& plugin_;
};

}  // namespace

const LoadedPlugin& load_plugin(const std::filesystem::path& path, const std::string& field) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(field + ": plugin '" + path.string() + "' is not a file");
  const auto canonical = std::filesystem::canonical(path, ec);
  if (ec) throw ConfigError(field + ": cannot resolve plugin path '" + path.string() + "'");
  std::lock_guard lock(plugins_mutex());
  for (const auto& p : plugins())
    if (p.path == canonical) return p;
  check_elf_shared_object(field, canonical);  // a truncated file is an error, not SIGBUS
  // RTLD_LOCAL: the plugin's own copies of optbench symbols stay private.
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw ConfigError(field + ": cannot load plugin '" + path.string() +
                      "': " + (why ? why : "unknown error"));
  }
  using Entry = const PluginDescription* (*)();
  void* symbol = dlsym(handle, OPTBENCH_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    dlclose(handle);
    throw ConfigError(field + ": '" + path.string() + "' is not an optbench plugin (no " +
                      OPTBENCH_PLUGIN_ENTRY_SYMBOL + " entry point; see core/plugin.hpp)");
  }
  const PluginDescription* description = reinterpret_cast<Entry>(symbol)();
  constexpr PluginAbiTag host_abi = current_plugin_abi();
  if (description == nullptr || !(description->abi == host_abi)) {
    const std::string theirs = description ? describe(description->abi) : "none";
    dlclose(handle);
    throw ConfigError(field + ": plugin '" + path.string() + "' was built against " + theirs +
                      "; this optbench has " + describe(host_abi) +
                      ": rebuild the plugin against this optbench");
  }
  LoadedPlugin plugin;
  plugin.name = description->name ? description->name : canonical.stem().string();
  plugin.path = canonical;
  Host host(plugin);
  // A failed registration leaves earlier entries of this plugin registered
  // (registries are append-only) but reports the plugin as not loaded.
  description->register_entries(host);
  plugins().push_back(std::move(plugin));
  // The handle is never closed: registered factories point into the library.
  return plugins().back();
}

std::vector<LoadedPlugin> loaded_plugins() {
  std::lock_guard lock(plugins_mutex());
  return plugins();
}

}  // namespace optbench
