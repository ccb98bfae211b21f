#include "problems/registry.hpp"

#include "problems/classic/functions.hpp"

namespace optbench {

const Registry<Problem>& problem_registry() {
  static const Registry<Problem> registry = [] {
    Registry<Problem> r("problem");
    for (auto& entry : classic_registry_entries()) r.add(std::move(entry));
    // One line per further problem:
    return r;
  }();
  return registry;
}

}  // namespace optbench
