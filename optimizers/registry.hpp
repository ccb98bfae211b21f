#pragma once
#include "core/optimizer.hpp"
#include "core/registry.hpp"

namespace optbench {
// Every optimiser optbench knows, by name.
const Registry<Optimizer>& optimizer_registry();
}  // namespace optbench
