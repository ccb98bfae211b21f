#pragma once
// Every optimiser optbench knows, by name: the built-in ones (registry.cpp)
// and any added from outside this tree, by a program linking optbench
// (register_optimizer or OPTBENCH_REGISTER_OPTIMIZER) or by a plugin.
#include "../core/optimizer.hpp"
#include "../core/registry.hpp"

namespace optbench {

[[nodiscard]] const Registry<Optimizer>& optimizer_registry();

// Adds an optimiser (ConfigError if the name is taken). Call before runs
// start: registration is not synchronised with lookups.
void register_optimizer(RegistryEntry<Optimizer> entry);

// Registers an entry (e.g. optimizer_entry(definition), core/optimizer.hpp)
// at static initialisation, from a program's own translation unit (not from a
// static library's, which the linker may drop).
struct OptimizerRegistration {
  explicit OptimizerRegistration(RegistryEntry<Optimizer> entry) {
    register_optimizer(std::move(entry));
  }
};

}  // namespace optbench

#define OPTBENCH_REGISTRY_CONCAT2(a, b) a##b
#define OPTBENCH_REGISTRY_CONCAT(a, b) OPTBENCH_REGISTRY_CONCAT2(a, b)
// OPTBENCH_REGISTER_OPTIMIZER(entry-expression) at namespace scope.
#define OPTBENCH_REGISTER_OPTIMIZER(entry)                                 \
  static const ::optbench::OptimizerRegistration OPTBENCH_REGISTRY_CONCAT( \
      optbench_optimizer_registration_, __LINE__) {                        \
    entry                                                                  \
  }
