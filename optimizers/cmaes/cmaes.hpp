#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy, as given in
// N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772
// (2016), with the restart schemes
//   IPOP:  A. Auger & N. Hansen, "A restart CMA evolution strategy with
//          increasing population size", CEC 2005, pp. 1769-1776;
//   BIPOP: N. Hansen, "Benchmarking a BI-population CMA-ES on the BBOB-2009
//          function testbed", GECCO 2009 workshop, pp. 2389-2396.
//
// One (mu/mu_w, lambda)-CMA-ES run, the tutorial's Table 1 and Fig. 6:
//   lambda = 4 + floor(3 ln n), mu = floor(lambda / 2),
//   w_i = ln((lambda + 1) / 2) - ln i for i <= mu, normalised to sum 1
//   (positive weights only), mu_eff = 1 / sum w_i^2,
//   c_sigma = (mu_eff + 2) / (n + mu_eff + 5),
//   d_sigma = 1 + 2 max(0, sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma,
//   c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n),
//   c_1 = 2 / ((n + 1.3)^2 + mu_eff),
//   c_mu = min(1 - c_1, 2 (mu_eff - 2 + 1 / mu_eff) / ((n + 2)^2 + mu_eff)),
//   E||N(0, I)|| ~ sqrt(n) (1 - 1 / (4 n) + 1 / (21 n^2)).
// Sampling y_k = B D z_k, x_k = m + sigma y_k; recombination
// m <- m + sigma <y>_w (c_m = 1); cumulative step-size adaptation
// p_sigma <- (1 - c_sigma) p_sigma + sqrt(c_sigma (2 - c_sigma) mu_eff) C^-1/2 <y>_w,
// sigma <- sigma exp(min(1, c_sigma / d_sigma (||p_sigma|| / E||N|| - 1)))
// (the cap at exp(1) is the one in Hansen's reference code purecma; it only
// matters in the first generations); h_sigma = [||p_sigma|| / sqrt(1 -
// (1 - c_sigma)^(2 (g + 1))) < (1.4 + 2 / (n + 1)) E||N||];
// p_c <- (1 - c_c) p_c + h_sigma sqrt(c_c (2 - c_c) mu_eff) <y>_w;
// C <- (1 - c_1 - c_mu + (1 - h_sigma) c_1 c_c (2 - c_c)) C
//      + c_1 p_c p_c^T + c_mu sum_i w_i y_i:lambda y_i:lambda^T
// (rank-one and rank-mu updates). B and D come from an eigendecomposition of
// C done lazily, every max(1, floor(1 / (10 n (c_1 + c_mu)))) generations
// (tutorial, Appendix B.2), so between two decompositions the sampling and
// C^-1/2 use the last B and D.
//
// Coordinates: the search runs in the unit box u in [0, 1]^n, evaluated at
// x = lower + (upper - lower) u, so sigma0 is a fraction of each box width
// (default 0.3) and the initial C is the identity there. The initial mean of
// each run is uniform in the box.
//
// Box constraints (the tutorial's Appendix B, "Boundaries and Constraints",
// lists resampling, repair and penalisation; we offer the first two):
//   "reflect" (default): repair by mirroring every coordinate into [0, 1]
//     (u -> triangle wave of period 2). The repaired point is the one
//     evaluated and the one that enters the updates (Lamarckian repair). The
//     mirror is 1-Lipschitz and fixes the mean, which lies inside the box, so
//     a repaired step is never longer than the sampled one and cumulative
//     step-size adaptation is not inflated by the repair.
//   "resample": an infeasible sample is redrawn up to 10 times, then
//     reflected as above.
//
// Stopping criteria of one run (Hansen 2009, sec. 2, and the tutorial's
// Appendix B.3), each triggering a restart while budget remains:
//   MaxIter   g > 100 + 50 (n + 3)^2 / sqrt(lambda);
//   TolFun    the range of the best values of the last 10 + ceil(30 n / lambda)
//             generations and of all values of the current one < 1e-12;
//   TolX      sigma |p_c,i| and sigma sqrt(C_ii) < 1e-12 sigma0 for all i;
//   NoEffectAxis  m does not change when 0.1 sigma d_j b_j is added,
//             j = g mod n;
//   NoEffectCoord m_i does not change when 0.2 sigma sqrt(C_ii) is added;
//   ConditionCov  cond(C) > 1e14;
//   Stagnation    over the last max(120 + 30 n / lambda, 0.2 g) generations
//             the median of the newest 30 % of both the per-generation best
//             and median values is no better than that of the oldest 30 %;
//   TolUpSigma    sigma / sigma0 > 1e20 sqrt(max eig C) (divergence).
// A run also ends when C stops being numerically positive definite or a
// value stops being finite; a run in the small BIPOP regime ends after its
// evaluation allowance.
//
// Restarts ("restarts"): every restart starts from a fresh uniform mean.
//   "bipop" (default): Hansen 2009. The first run uses lambda_def and sigma0
//     and is accounted as a small-regime run; then, while the small regime
//     has used fewer evaluations than the large one, a small-regime run with
//     lambda_s = floor(lambda_def M^(U1^2)), sigma0 0.01^U2 (U1, U2 uniform,
//     M = 2^(large runs so far)) and at most half the large regime's
//     evaluations so far; otherwise a large-regime run with lambda doubled.
//   "ipop": Auger & Hansen 2005, lambda doubles at every restart, sigma0 kept.
//   "none": no population increase; after a stopping criterion the same
//     configuration restarts (the optimiser contract is to use the whole
//     budget), i.e. independent restarts of the default CMA-ES.
// lambda is capped at 2^12 lambda_def.
//
// Everything random comes from the run's Rng in a fixed order (the normal
// draws of a generation, column by column); the batch of lambda candidates
// is evaluated in one call, so results do not depend on the thread count.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> cmaes_optimizer_entry();

}  // namespace optbench
