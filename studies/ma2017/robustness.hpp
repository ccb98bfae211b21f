#pragma once
// Robustness of the hover controller, which the paper claims but does not
// measure: loop-at-a-time gain and phase margins at the plant input, the
// loop transfer recovery comparison (DEFINITION.md section 6), and a Monte Carlo over
// model uncertainty (every parameter perturbed independently, uniformly).
#include <cstdint>
#include <vector>

#include "flight/closed_loop.hpp"

namespace optbench::heli {

using control::Matrix;
using control::StateSpace;

// The controller is a heli::Design (problems/helicopter/design.hpp): the
// target loop is heli::target_loop(design); the LQG/LTR loop needs a design
// with a Kalman filter (design_lqg with rho > 0).
// The LQG loop broken at the plant input, K_LQG(s) G(s), G = (A_in, B_in, C_in):
// heli::lqg_loop(design, design.lqg); ConfigError when the design has no filter.
StateSpace lqg_input_loop(const Design& design);

// Margins of one scalar loop l(s) under negative feedback u = -l u. Gain
// margins are factors (also given in dB): `upper` is the smallest factor
// > 1 at a phase crossover (+inf when none), `lower` the largest factor < 1
// (0 when none), i.e. the loop stays stable for gains in (lower, upper)
// when it is stable at gain 1. Phase margin in degrees is the smallest
// |180 + arg l| over gain crossovers (+inf when |l| never crosses 1).
struct LoopMargins {
  double gain_upper = 0, gain_lower = 0;
  double gain_upper_db = 0, gain_lower_db = 0;
  double phase_margin_deg = 0;
  double phase_crossover = 0;  // rad/s of the limiting upper gain margin (0 if none)
  double gain_crossover = 0;   // rad/s of the limiting phase margin (0 if none)
};
// Grid of `points` from 10^lo to 10^hi rad/s, each sign change refined by bisection.
LoopMargins scalar_loop_margins(const StateSpace& scalar_loop, double lo = -4, double hi = 5,
                                int points = 4000);
// Loop-at-a-time margins of a square MIMO loop L: channel j broken, the
// others closed with unity negative feedback.
std::vector<LoopMargins> loop_at_a_time_margins(const StateSpace& loop);
// The scalar loop seen by channel j with the other channels closed.
StateSpace loop_at_a_time(const StateSpace& loop, int channel);

// Loop transfer recovery at one rho: heli::loop_recovery (design.hpp).

// Monte Carlo over model uncertainty: each of the 25 parameters of the model
// multiplied by (1 + spread (2U - 1)), U uniform on [0, 1), independently per
// sample. All factors are drawn up front from one Rng(seed) in sample order,
// then the samples are analysed in parallel (tbb) with pure functions, so the
// result is bit-identical whatever the thread count. The controller is the
// one designed on the nominal model; only the plant changes.
struct MonteCarloSample {
  bool stable_state = false;     // full-state-feedback loop (the tuned one)
  bool stable_observer = false;  // LQG/LTR inner controller (needs a Kalman gain)
  double cost_state = 0;         // F on the perturbed plant (unstable: DEFINITION.md's penalty)
  double cost_observer = 0;
  double max_real_state = 0, max_real_observer = 0;
};
struct MonteCarloResult {
  double spread = 0;
  std::uint64_t seed = 0;
  std::vector<MonteCarloSample> samples;
  double nominal_cost_state = 0, nominal_cost_observer = 0;
  double fraction_stable_state = 0, fraction_stable_observer = 0;
};
MonteCarloResult monte_carlo(const Model& nominal, const Design& design, int samples, double spread,
                             std::uint64_t seed);
// The perturbed model of sample `index` (same draws as monte_carlo).
Model perturbed_model(const Model& nominal, double spread, std::uint64_t seed, int index);

}  // namespace optbench::heli
