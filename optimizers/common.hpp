#pragma once
// Small helpers shared by the optimisers (inline: they sit on hot paths).
#include <algorithm>

#include "core/rng.hpp"
#include "core/types.hpp"

namespace optbench {

// x ~ U(lower, upper) componentwise.
template <class Column>
void sample_uniform(const Bounds& bounds, Rng& rng, Column&& x) {
  for (Eigen::Index j = 0; j < bounds.dimension(); ++j)
    x(j) = rng.uniform(bounds.lower(j), bounds.upper(j));
}

// Componentwise clamp into the box.
template <class Column>
void clamp_to(const Bounds& bounds, Column&& x) {
  for (Eigen::Index j = 0; j < bounds.dimension(); ++j)
    x(j) = std::clamp(x(j), bounds.lower(j), bounds.upper(j));
}

}  // namespace optbench
