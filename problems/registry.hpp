#pragma once
// Every problem optbench knows, by name (options are validated JSON): the
// built-in families (registry.cpp) and any added from outside this tree, by a
// program linking optbench (register_problem or OPTBENCH_REGISTER_PROBLEM) or
// by a plugin.
#include "../core/problem.hpp"
#include "../core/registry.hpp"

namespace optbench {

[[nodiscard]] const Registry<Problem>& problem_registry();

// Adds a problem (ConfigError if the name is taken). Call before runs start.
void register_problem(RegistryEntry<Problem> entry);

struct ProblemRegistration {
  explicit ProblemRegistration(RegistryEntry<Problem> entry) { register_problem(std::move(entry)); }
};

}  // namespace optbench

#define OPTBENCH_PROBLEM_CONCAT2(a, b) a##b
#define OPTBENCH_PROBLEM_CONCAT(a, b) OPTBENCH_PROBLEM_CONCAT2(a, b)
// OPTBENCH_REGISTER_PROBLEM(entry-expression) at namespace scope.
#define OPTBENCH_REGISTER_PROBLEM(entry)                                \
  static const ::optbench::ProblemRegistration OPTBENCH_PROBLEM_CONCAT( \
      optbench_problem_registration_, __LINE__) {                       \
    entry                                                               \
  }
