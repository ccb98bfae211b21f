#pragma once
// Particle Swarm Optimisation with Clerc-Kennedy constriction, ring (lbest)
// or global-best topology (Kennedy & Eberhart, "Particle swarm optimization", ICNN 1995;
// Clerc & Kennedy, "The particle swarm - explosion, stability, and convergence
// in a multidimensional complex space", IEEE TEC 6(1):58-73, 2002).
//
// v <- chi v + c1 r1 (p_i - x) + c2 r2 (g - x), x <- x + v, with r1, r2 ~ U[0,1]
// per component; chi = 0.7298, c1 = c2 = 1.49618. This is Clerc & Kennedy's
// constricted update chi (v + phi1 r1 (p - x) + phi2 r2 (g - x)) with
// phi1 = phi2 = 2.05 and the products c = chi * phi written out (Eberhart &
// Shi, "Comparing inertia weights and constriction factors in particle swarm
// optimization", CEC 2000).
// Velocity clamp: |v_j| <= vmax * (upper_j - lower_j), vmax = 0.5 by default.
// Bounds: a component leaving the box is put on the bound and its velocity
// set to zero ("absorbing walls", Robinson & Rahmat-Samii, IEEE TAP 52(2), 2004).
// Synchronous: the swarm moves, is evaluated as one batch, then the personal
// bests are updated; each particle's informant is fixed for a generation.
//
// Topology (default "ring"): the informant of particle i is the best personal
// best among its ring neighbours i +- 1, ..., i +- k, itself excluded: the
// lbest-k ring of Mohais et al. ("Neighborhood re-structuring in particle
// swarm optimization", AI 2005, LNCS 3809) with k = 2, which is pagmo2's
// default `pso` (variant 5, lbest, neighb_param 4 = 2 k); ring topologies
// trade speed for resistance to premature convergence (Kennedy & Mendes,
// "Population structure and particle swarm performance", CEC 2002).
// "gbest": the best of the whole swarm. Default swarm size 20.
// Preset "ma2017": gbest (the topology before this default changed, which the
// paper study keeps using). Measured on Rastrigin-30, 200,000 evaluations,
// swarm 20, 7 seeds, medians: gbest 64.7; ring k = 1 with itself 59.7; ring
// k = 2 without itself 48.8; pagmo2 2.18 `pso` defaults (asynchronous lbest,
// k = 2): 53.7; its gbest: 71.6. Sphere-30: ring k = 2 3e-97, gbest 1e-105.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> pso_optimizer_entry();

}  // namespace optbench
