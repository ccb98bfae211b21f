#pragma once
// Uniform random search: candidates drawn independently and uniformly from
// the box, the baseline every comparison should include (Brooks, "A
// discussion of random methods for seeking maxima", Operations Research
// 6(2):244-251, 1958; used as the reference floor e.g. by Bergstra & Bengio,
// "Random search for hyper-parameter optimization", JMLR 13:281-305, 2012).
// Batched: each iteration draws `batch` candidates (default 100) and
// evaluates them in one call; the draws come from the run's Rng in candidate
// order, so results do not depend on the thread count.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> random_optimizer_entry();

}  // namespace optbench
