#include "optbench/optimizers/registry.hpp"

#include "optbench/optimizers/abc/abc.hpp"
#include "optbench/optimizers/cmaes/cmaes.hpp"
#include "optbench/optimizers/de/de.hpp"
#include "optbench/optimizers/ga/ga.hpp"
#include "optbench/optimizers/jade/jade.hpp"
#include "optbench/optimizers/jde/jde.hpp"
#include "optbench/optimizers/lshade/lshade.hpp"
#include "optbench/optimizers/pso/pso.hpp"
#include "optbench/optimizers/random/random_search.hpp"

namespace optbench {
namespace {

Registry<Optimizer>& registry() {
  // One entry per built-in optimiser, in the order `optbench list` shows them.
  static Registry<Optimizer> r(
      "optimizer", {abc_optimizer_entry(), ga_optimizer_entry(), de_optimizer_entry(),
                    pso_optimizer_entry(), lshade_optimizer_entry(), jade_optimizer_entry(),
                    jde_optimizer_entry(), cmaes_optimizer_entry(), random_optimizer_entry()});
  return r;
}

}  // namespace

const Registry<Optimizer>& optimizer_registry() { return registry(); }

void register_optimizer(RegistryEntry<Optimizer> entry) { registry().add(std::move(entry)); }

}  // namespace optbench
