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
// with tau1 = tau2 = 0.1, the paper's values; the trial uses F' and CR', and
// when it replaces its parent (not worse) F' and CR' replace F_i and CR_i,
// otherwise the old values stay.
// F range: the paper has F_l = 0.1, F_u = 0.9 (F' in [0.1, 1]). The default
// here keeps the upper end 1 and raises the lower one to F_l = sqrt(1 / NP)
// (0.224 at NP 20), F_u = 1 - F_l: Zaharie's critical value of F (D.
// Zaharie, "Critical values for the control parameters of differential
// evolution algorithms", MENDEL 2002): without selection, one generation of
// DE/rand/1/bin multiplies the population variance by 2 F^2 CR - 2 CR / NP +
// CR^2 / NP + 1, which is below 1 (the population contracts by variation
// alone, the premature convergence she analyses) when F < sqrt((1 - CR/2) /
// NP), at most sqrt(1 / NP) over CR in [0, 1]. With NP = 20 the paper's F_l =
// 0.1 lies below it, so individuals that adapt to a small F shrink the
// population's spread by variation alone; consistent with that, with F_l =
// 0.1 Rosenbrock-30 runs crawl (200,000 evaluations: median 4.6, runs spread
// between 0 and 20, none restarted). With F_l = sqrt(1 / NP) the Rosenbrock-30
// median falls to about 1e-5 and the BBOB losses against pagmo2's de1220 at
// 20,000 evaluations from 5 to 2 (results/optimizer-quality.md). "F_lower": 0.1, "F_upper": 0.9
// give the paper's range. Population 20 by default. The paper used NP = 100 for its 30-D benchmarks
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
// start); F_l = sqrt(1 / NP) follows the halved NP. Not the default: at the
// comparison's budgets (R = 2, NP 80 -> 20, measured with the paper's F
// range) it lost to pagmo2's de1220 on 3 BBOB functions instead of 5 but
// missed the helicopter bar (results/optimizer-quality.md).
// Out-of-box components go to the parent midpoint (Price, Storn & Lampinen
// 2005, as in `de`; the paper does not state its rule).
// One generation is one batch of NP trials.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> jde_optimizer_entry();

}  // namespace optbench
