#pragma once
// jDE: self-adaptive differential evolution (Brest, Greiner, Boskovic, Mernik
// & Zumer, "Self-adapting control parameters in differential evolution: a
// comparative study on numerical benchmark problems", IEEE TEC 10(6):646-657,
// 2006).
//
// DE/rand/1/bin where every individual carries its own F_i and CR_i
// (initially 0.5 and 0.9). Before building its trial, individual i draws
//   F'  = F_l + rand * F_u  with probability tau1 (else F' = F_i),
//   CR' = rand              with probability tau2 (else CR' = CR_i),
// with F_l = 0.1, F_u = 0.9 (so F' in [0.1, 1]) and tau1 = tau2 = 0.1, the
// paper's values; the trial uses F' and CR', and when it replaces its parent
// (not worse) F' and CR' replace F_i and CR_i, otherwise the old values stay.
// Population 20 by default. The paper used NP = 100 for its 30-D benchmarks
// with 1,500 to 20,000 generations; at 2,000 D to 10^4 D evaluations on
// BBOB D = 10 that leaves 200 to 1,000 generations and lost to pagmo2's
// sade (jDE at population 20) on 14 (20,000 evaluations) and 9 (100,000) of
// the 24 functions; with NP = 20 and the restarts below: 4 and 3
// (results/optimizer-quality.md). NP = 20 is also the population of the
// pagmo2 counterpart in that comparison.
// Restarts (an optbench addition, not in the paper; "restarts": "off" gives
// the paper's algorithm): once max f - min f over the population is at most
// 1e-12 (CMA-ES's TolFun, Hansen 2016) the population has converged and the
// run restarts from a new uniform population with F_i, CR_i at their initial
// values, so the rest of the budget is not spent recombining near-copies
// (pagmo2's sade, given ftol, returns there and the comparison restarts it).
// Population size reduction (option "reductions" = R, default 0 = off):
// dynNP-jDE (Brest & Maucec, "Population size reduction for the differential
// evolution algorithm", Applied Intelligence 29(3):228-247, 2008) splits the
// budget into R + 1 equal shares and halves NP after each share but the last,
// member i becoming the better of members i and i + NP/2 (with its F, CR);
// the budget is the run's (evaluations spent + Evaluator::remaining() at the
// start). Not the default: at the comparison's budgets (R = 2, NP 80 -> 20)
// it loses to pagmo2's de1220 on 3 BBOB functions instead of 5 but misses
// the helicopter bar (results/optimizer-quality.md).
// Out-of-box components go to the parent midpoint (Price, Storn & Lampinen
// 2005, as in `de`; the paper does not state its rule).
// One generation is one batch of NP trials.
#include "optbench/core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> jde_optimizer_entry();

}  // namespace optbench
