#pragma once
// JADE: adaptive differential evolution with optional external archive
// (Zhang & Sanderson, IEEE TEC 13(5):945-958, 2009), the archive variant.
//
// Each generation, individual i draws CR_i ~ N(mu_CR, 0.1) clipped to [0, 1]
// and F_i ~ Cauchy(mu_F, 0.1), redrawn while <= 0 and truncated to 1; the
// trial is current-to-pbest/1/bin (v = x_i + F_i (x_pbest - x_i) +
// F_i (x_r1 - x~_r2), pbest among the best max(1, round(p NP)), x~_r2 from
// population u archive), out-of-box components go to the parent midpoint
// (the paper's rule), and the trial replaces its parent only when strictly
// better; the replaced parent enters the archive (at most NP members, a
// random one replaced when full) and (CR_i, F_i) are recorded as successes.
// After the generation
//   mu_CR <- (1 - c) mu_CR + c mean_A(S_CR),   mu_F <- (1 - c) mu_F + c mean_L(S_F),
// with the arithmetic mean of S_CR and the Lehmer mean sum F^2 / sum F of S_F.
// Defaults are the paper's: c = 0.1, p = 0.05, mu_CR = mu_F = 0.5 initially,
// archive size NP. Population: the paper used NP = 30 at D = 30 and NP = 100
// at D = 100; 0 (the default) means max(30, D), which matches both.
// One generation is one batch of NP trials.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> jade_optimizer_entry();

}  // namespace optbench
