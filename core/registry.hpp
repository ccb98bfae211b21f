#pragma once
// A registry maps names to factories. Optimisers and problems each have one
// (optimizers/registry.cpp, problems/registry.cpp); adding an entry is one line.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/errors.hpp"
#include "core/parameters.hpp"

namespace optbench {

template <class T>
struct RegistryEntry {
  std::string name;
  std::string summary;  // one line, with the source it follows
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<T>(const nlohmann::json& parameters)> make;
};

template <class T>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}
  void add(RegistryEntry<T> entry) { entries_.push_back(std::move(entry)); }
  [[nodiscard]] const std::vector<RegistryEntry<T>>& entries() const { return entries_; }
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

}  // namespace optbench
