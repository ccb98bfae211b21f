#pragma once
// L-SHADE: success-history based adaptive differential evolution with linear
// population size reduction (Tanabe & Fukunaga, "Improving the search
// performance of SHADE using linear population size reduction", IEEE CEC
// 2014, 1658-1665; SHADE itself: Tanabe & Fukunaga, IEEE CEC 2013).
//
// Each generation, individual i draws a memory slot r in [0, H) and
//   CR_i ~ N(M_CR[r], 0.1) clipped to [0, 1] (0 when M_CR[r] holds the
//          terminal value, which once set is kept for the rest of the run),
//   F_i  ~ Cauchy(M_F[r], 0.1), redrawn while <= 0, truncated to 1,
// builds a current-to-pbest/1/bin trial with pbest among the best
// max(2, round(p NP)) and the second difference vector drawn from population
// u archive, repairs out-of-box components to the parent midpoint, and the
// trial replaces its parent when not worse. A strictly better trial sends the
// parent to the archive (|A| <= round(r_arc NP), random member replaced when
// full) and records (CR_i, F_i, |delta f|). After the generation, slot k of
// the memory becomes the weighted Lehmer means (weights |delta f| / sum) of
// the successful CR and F values (M_CR[k] becomes terminal when every
// successful CR was 0), k advancing cyclically.
// Linear population size reduction: after each generation
//   NP = round(N_init + (N_min - N_init) NFE / MAX_NFE),
// the worst individuals are removed and the archive shrinks with it; NFE
// counts every evaluation of this run and MAX_NFE is the run's evaluation
// budget (evaluations already spent + Evaluator::remaining() at the start),
// so the last generation runs with N_min individuals.
// Defaults are the paper's CEC 2014 settings: N_init = 18 D, N_min = 4,
// r_arc = 2.6, p = 0.11, H = 6, memories initialised to 0.5.
// One generation is one batch of NP trials.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> lshade_optimizer_entry();

}  // namespace optbench
