#include "problems/registry.hpp"

#include "problems/classic/functions.hpp"
#include "problems/helicopter/problem.hpp"
#include "problems/sysid/sysid_problem.hpp"

namespace optbench {

const Registry<Problem>& problem_registry() {
  static const Registry<Problem> registry = [] {
    Registry<Problem> r("problem");
    for (auto& entry : classic_registry_entries()) r.add(std::move(entry));
    // One line per further problem:
    r.add(heli::helicopter_registry_entry());
    for (auto& entry : sysid::sysid_registry_entries()) r.add(std::move(entry));
    return r;
  }();
  return registry;
}

}  // namespace optbench
