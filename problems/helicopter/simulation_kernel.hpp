#pragma once
// The three step experiments of the fitness (spec section 5) in closed form
// over blocks of samples; internal to the helicopter problem.
#include <Eigen/Core>

namespace optbench::heli {

struct StepCosts {
  double itae = 0.0;    // sum_e sum_k dt t_k ||P_ref - p(t_k)||_1
  double effort = 0.0;  // sum_e sum_k dt delta(t_k)' delta(t_k)
};

// a_closed: the Hurwitz 20-state loop (state layout of design.hpp), whose
// reference input enters the outer integrators as x_p' = p - P_ref;
// c_input: delta = c_input x. Samples k = 1..samples at t_k = k dt.
// samples must be a multiple of step_block.
inline constexpr int step_block = 40;
StepCosts step_costs(const Eigen::Matrix<double, 20, 20>& a_closed,
                     const Eigen::Matrix<double, 4, 20>& c_input, double dt, int samples);

}  // namespace optbench::heli
