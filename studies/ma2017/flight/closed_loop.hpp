#pragma once
// The linear hover closed loop at psi = 0 (DEFINITION.md section 5), assembled for any
// plant (A 11x11, B 11x4) and any heli::Design, either with full-state
// feedback (the loop the optimisers tune) or with the observer-based LQG
// inner controller (DEFINITION.md section 6). Used for step responses (Fig. 9), the
// fitness F on perturbed plants (Monte Carlo) and stability checks.
#include <vector>

#include "../../../problems/helicopter/design.hpp"

namespace optbench::heli::flight {

using control::Matrix;

enum class InnerFeedback { state, observer };

// States [x (11), p (3), x_i (3), x_p (3)] and, for `observer`, x_hat (8).
// Inputs  [P_ref north east down (3), psi_r (1)].
// Outputs [p (3), delta col lat lon ped (4), plant x (11)].
struct ClosedLoop {
  control::StateSpace system;
  InnerFeedback feedback = InnerFeedback::state;
};
inline constexpr int output_position = 0;
inline constexpr int output_input = 3;
inline constexpr int output_state = 7;

ClosedLoop hover_closed_loop(const Matrix& plant_a, const Matrix& plant_b, const Design& design,
                             InnerFeedback feedback);

// The time history of one step experiment, sampled at t_k = k dt, k = 0..steps.
struct StepTrace {
  double dt = 0.01;
  Matrix outputs;  // (steps + 1) x 18, columns as ClosedLoop outputs
};
// From rest at the origin with the constant input `reference` (4).
StepTrace simulate_step(const ClosedLoop& loop, const Eigen::Vector4d& reference, double duration,
                        double dt);

// The fitness of DEFINITION.md section 5 (checks 2 and 3) on an assembled loop:
// 1e6 (1 + max(0, max Re lambda)) when the loop is not stable, otherwise the
// sum over north, east and down unit steps of dt (l1 t ||P_ref - p||_1 +
// l2 delta' delta), T = 20 s, dt = 0.01 s. Always finite.
double step_cost(const ClosedLoop& loop, double l1 = 1.0, double l2 = 1.0);
inline constexpr double unstable_cost_scale = 1e6;

// Step-response figures of one response channel (our definitions, not
// part of DEFINITION.md): overshoot in % of the final reference, 10-90 % rise time, 2 %
// settling time (last exit from the +-2 % band; infinite if never inside),
// peak cross-axis coupling = largest |other position| in m (per unit step)
// and largest |psi| in rad.
struct StepMetrics {
  double overshoot_percent = 0;
  double rise_time = 0;
  double settling_time = 0;
  double peak_cross_position = 0;
  double peak_cross_heading = 0;
};
// axis 0..2: position north/east/down, 3: heading psi. `size` is the step size.
StepMetrics step_metrics(const StepTrace& trace, int axis, double size);

}  // namespace optbench::heli::flight
