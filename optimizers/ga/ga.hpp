#pragma once
// Real-coded genetic algorithm.
//
// Selection: binary tournament (Goldberg & Deb, "A comparative analysis of
// selection schemes used in genetic algorithms", FOGA 1991).
// Crossover: simulated binary crossover, SBX, in its original form (Deb &
// Agrawal, "Simulated binary crossover for continuous search space", Complex
// Systems 9:115-148, 1995), applied to a pair with probability `crossover`,
// each variable spread with probability 0.5, distribution index eta_c;
// children are clamped into the box.
// Mutation: polynomial mutation, original form (Deb & Goyal, "A combined
// genetic adaptive search (GeneAS)", Computer Science and Informatics 26(4),
// 1996), each gene mutated with probability `mutation`, distribution index
// eta_m, clamped into the box.
// Elitism: the `elites` best pass unchanged and are not re-evaluated.
// One generation = population - elites new children, evaluated as one batch.
//
// Defaults: population 20, crossover 0.9, mutation 1/D, eta_c = eta_m = 20,
// binary tournament, 1 elite: the standard real-coded settings of Deb
// ("Multi-Objective Optimization using Evolutionary Algorithms", Wiley 2001,
// and NSGA-II, Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 6(2), 2002: p_c =
// 0.9, p_m = 1/n, eta_c = eta_m = 20).
// Preset "ma2017": the paper's GA (Ma, Wu & Ding 2017): population 20,
// crossover 0.8, mutation 0.2 per gene, eta_c 15, eta_m 20, 1 elite,
// tournament 2 (the defaults before they changed).
// Why the change: with mutation 0.2 a 30-D child gets 6 genes moved by
// polynomial steps of a few percent of the box width, which undoes most of
// what selection and SBX achieved near an optimum. Measured on Sphere-30,
// 200,000 evaluations, population 20, 5 seeds, medians: paper preset 16;
// paper preset with mutation 1/D: 1.4e-6; defaults: 3.4e-7; pagmo2 2.18
// `sga` (SBX, polynomial, tournament 2, its (mu + lambda) survival) with the
// paper's settings: 0.61. Stronger selection alone does not cure it: (mu +
// lambda) survival with mutation 0.2 gave 5.2, and with 1/D 9e-4 (worse than
// generational with one elite), so the GA keeps its generational scheme.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> ga_optimizer_entry();

}  // namespace optbench
