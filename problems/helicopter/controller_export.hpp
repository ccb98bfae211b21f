#pragma once
// Controllers out: a tuned helicopter controller (design.hpp) as data that
// flight code and analysis tools can load. `controller_export` gives one JSON
// object (format "optbench-controller/1"):
//   - "weights": z, n1..n8, l1, l2 and F, ITAE, effort as evaluated;
//   - "matrices": every matrix with named rows and columns: the gains K_x,
//     K_i, K = [K_x K_i] (inner attitude LQI, u_in = -K [x_in; x_i]), F (outer
//     position LQI, u_out = -F [p v x_p]), G_a (conversion unit, u~ = G_a^-1
//     u_out), the continuous 20-state closed loop A, B (input P_ref N E D), C
//     (outputs: position N E D, then plant inputs col lat lon ped), D = 0, and
//     its exact ZOH discretisation Phi, Gamma at the fitness's dt = 0.01 s;
//   - "step_info": per step experiment (N, E, D), the on-axis position
//     response summarised with python-control's step_info definitions and
//     names (RiseTime 10-90 %, SettlingTime 2 %, SettlingMin, SettlingMax,
//     Overshoot and Undershoot in %, Peak, PeakTime, SteadyStateValue);
//   - "margins": loop-at-a-time gain and phase margins at the plant input of
//     the whole two-loop controller (channel col, lat, lon or ped broken, the
//     other three closed), and each channel's balanced (skew 0) disk margin
//     alpha with its disk gain margins [gmin, gmax] and disk phase margin
//     (Seiler, Packard & Gahinet 2020; control/margins.hpp), from 3000
//     log-spaced frequencies in [1e-4, 1e5] rad/s plus the closed-loop modes;
//   - "matrices" also hold the plant's input matrix B_plant (11 x 4) and B_u
//     (the same in the 20 closed-loop states), from which, with A_cl and the
//     plant-input rows of C_cl, the margins can be recomputed, and the gains
//     in MATLAB's `lqi` integrator sign (K_i_matlab, K_matlab, F_matlab);
//   - "conventions": the integrator sign, the margin recipe, what null means
//     (control/controller_json.hpp).
// control/controller_writers.hpp turns the object into a MATLAB/Octave script
// or a Python snippet with the same content.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "../../control/control.hpp"
#include "design.hpp"

namespace optbench::heli {

// Throws NumericalError when the design fails (no controller to export).
nlohmann::json controller_export(const Model& model, const Weights& weights,
                                 const FitnessOptions& options = {});

// Margins of the scalar loop l(s) = c (sI - A)^-1 b under negative feedback
// by dense solves (the reference the faster control/margins.hpp is tested
// against),
// on a log grid of `points` from 10^lo to 10^hi rad/s with every crossing
// refined by bisection. Gain margins are factors: `gain_upper` the smallest
// > 1 at a phase crossover (+inf if none), `gain_lower` the largest < 1 (0 if
// none); phase margin the smallest |180 + arg l| in degrees over gain
// crossovers (+inf if |l| never crosses 1).
struct ScalarMargins {
  double gain_upper = 0, gain_lower = 0, phase_margin_deg = 0;
  // rad/s of the limiting gain margin (nearest 0 dB) and phase margin, and
  // of the upper and lower gain margins' phase crossovers (0 if none).
  double phase_crossover = 0, gain_crossover = 0;
  double phase_crossover_upper = 0, phase_crossover_lower = 0;
};
ScalarMargins scalar_margins(const control::Matrix& a, const control::Matrix& b,
                             const control::Matrix& c, double lo = -4, double hi = 5,
                             int points = 3000);

}  // namespace optbench::heli
