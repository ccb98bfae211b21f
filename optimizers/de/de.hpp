#pragma once
// Differential Evolution (Storn & Price, "Differential evolution - a simple
// and efficient heuristic for global optimization over continuous spaces",
// J. Global Optimization 11:341-359, 1997).
//
// Strategies (mutant v, then crossover with the target x_i):
//   rand1exp (default)  v = x_r1 + F (x_r2 - x_r3), exponential crossover: L
//                       consecutive components (cyclically, from a random
//                       start) come from v, P(L >= k) = CR^(k-1) (Storn &
//                       Price 1997, their DE1 scheme; pagmo2's default `de`);
//   rand1bin            same mutant, binomial crossover: each component from v
//                       with probability CR, one (jrand) always;
//   best1bin            v = x_best + F (x_r1 - x_r2), binomial;
//   currenttopbest1bin  v = x_i + F (x_pbest - x_i) + F (x_r1 - x_r2), pbest
//                       among the best max(1, round(p NP)), binomial (Zhang &
//                       Sanderson 2009, JADE without archive; p = 0.05).
// r1, r2, r3 distinct and != i; greedy one-to-one selection (ties go to the
// trial, which lets the population drift across plateaus).
// Generation-synchronous: all NP trials come from the current population and
// are evaluated as one batch.
// Out of bounds: a violating component is set to the midpoint of the target
// vector's component and the violated bound (Price, Storn & Lampinen,
// "Differential Evolution: A Practical Approach", Springer 2005, sec. 4.4),
// which keeps the search inside the box without piling points on the bound.
//
// Defaults: rand1exp, F = 0.8, CR = 0.9 (the defaults of pagmo2's `de`, after
// Storn & Price's DE1) and NP = 20 (see below). Why not rand/1/bin, F = 0.5, CR = 0.9,
// NP = 10 D (the "ma2017" preset, the earlier defaults): at NP = 20 < D = 30
// binomial crossover with CR = 0.9 takes ~90 % of every trial from the
// mutant, which lies in the affine hull of the population (dimension <= 19),
// and with F = 0.5 the population collapses before crossover restores the
// lost directions: DE's stagnation (Lampinen & Zelinka, "On stagnation of the
// differential evolution algorithm", MENDEL 2000). Measured on Sphere-30,
// 200,000 evaluations, NP = 20, 5 seeds, medians: rand1bin F 0.5 CR 0.9: 129;
// rand1bin F 0.8: 1e-48; rand1bin CR 0.3: 4e-165; rand1exp F 0.5 CR 0.9
// (about 10 mutant components per trial): 2e-126; rand1exp F 0.8 CR 0.9:
// 2e-60 (pagmo2 2.18 `de` with the same settings: 1e-56). NP = 10 D = 300
// leaves 666 generations at that budget (Sphere-30 median 3.3), hence a fixed
// NP = 20; 0 still means 10 D.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> de_optimizer_entry();

}  // namespace optbench
