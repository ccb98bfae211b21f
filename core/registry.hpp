#pragma once
// A registry maps names to factories. Optimisers and problems each have one
// (optimizers/registry.hpp, problems/registry.hpp). Registration is open:
// the built-in entries are added in those registries' .cpp files, and code
// outside this repository adds its own with register_optimizer /
// register_problem, the OPTBENCH_REGISTER_* macros, or a plugin
// (core/plugin.hpp). Entries are added before any run starts (at static
// initialisation, or when a plugin is loaded); lookups are then read-only and
// safe from any thread.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "errors.hpp"
#include "parameters.hpp"

namespace optbench {

template <class T>
struct RegistryEntry {
  std::string name;
  std::string summary;  // one line, with the source it follows
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<T>(const nlohmann::json& parameters)> make;
  std::string origin = "built-in";  // or the plugin / program that added it
};

template <class T>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}
  // With `entries` added in order (ConfigError on a repeated name).
  Registry(std::string kind, std::vector<RegistryEntry<T>> entries) : Registry(std::move(kind)) {
    for (auto& entry : entries) add(std::move(entry));
  }
  // Adds an entry; a second entry of the same name is a ConfigError.
  void add(RegistryEntry<T> entry) {
    if (entry.name.empty()) throw ConfigError(kind_ + " registry: an entry needs a name");
    if (!entry.make) throw ConfigError(kind_ + " '" + entry.name + "' has no factory");
    for (const auto& e : entries_)
      if (e.name == entry.name)
        throw ConfigError(kind_ + " '" + entry.name + "' is already registered (by " + e.origin +
                          "); " + entry.origin + " cannot register it again");
    entries_.push_back(std::move(entry));
  }
  [[nodiscard]] const std::vector<RegistryEntry<T>>& entries() const { return entries_; }
  [[nodiscard]] bool contains(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return true;
    return false;
  }
  [[nodiscard]] const RegistryEntry<T>& find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return e;
    std::string names;
    for (const auto& e : entries_) names += (names.empty() ? "" : ", ") + e.name;
    throw ConfigError("unknown " + kind_ + " '" + name + "' (known: " + names + ")");
  }
  [[nodiscard]] std::unique_ptr<T> make(const std::string& name,
                                        const nlohmann::json& parameters) const {
    return find(name).make(parameters);
  }

 private:
  std::string kind_;
  std::vector<RegistryEntry<T>> entries_;
};

// The entry of something made from validated parameters (a problem family,
// usually): its factory parses the JSON against `parameters` (ConfigError
// naming `name`, the field and the value) and passes the result to `make`.
template <class T>
RegistryEntry<T> parsed_entry(std::string name, std::string summary,
                              std::vector<ParameterSpec> parameters,
                              std::function<std::unique_ptr<T>(const Parameters&)> make) {
  auto factory = [name, parameters, make = std::move(make)](const nlohmann::json& given) {
    return make(Parameters::parse(name, parameters, given));
  };
  return {std::move(name), std::move(summary), std::move(parameters), std::move(factory)};
}

}  // namespace optbench
