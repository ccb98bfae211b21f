#pragma once
#include "core/problem.hpp"
#include "core/registry.hpp"

namespace optbench {
// Every problem optbench knows, by name; options are validated JSON.
const Registry<Problem>& problem_registry();
}  // namespace optbench
