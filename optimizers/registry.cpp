#include "optimizers/registry.hpp"

#include "optimizers/abc/abc.hpp"
#include "optimizers/de/de.hpp"
#include "optimizers/ga/ga.hpp"
#include "optimizers/pso/pso.hpp"

namespace optbench {

const Registry<Optimizer>& optimizer_registry() {
  static const Registry<Optimizer> registry = [] {
    Registry<Optimizer> r("optimizer");
    // One line per optimiser:
    r.add(AbcOptimizer::registry_entry());
    r.add(GaOptimizer::registry_entry());
    r.add(DeOptimizer::registry_entry());
    r.add(PsoOptimizer::registry_entry());
    return r;
  }();
  return registry;
}

}  // namespace optbench
