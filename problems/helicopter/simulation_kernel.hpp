#pragma once
// The three step experiments of the fitness (DEFINITION.md section 5) in closed form
// over blocks of samples; internal to the helicopter problem.
#include <optional>

#include <Eigen/Core>

namespace optbench::heli {

struct StepCosts {
  double itae = 0.0;    // sum_e sum_k dt t_k ||P_ref - p(t_k)||_1
  double effort = 0.0;  // sum_e sum_k dt delta(t_k)' delta(t_k)
  // false when a stability check was asked for and the loop failed it
  // (DEFINITION.md section 5, check 2): then itae and effort were not computed.
  bool computed = true;
  // true when powers of the transition matrix proved the loop stable.
  bool certified = false;
  // The largest real part of a_closed's eigenvalues, when computed: the
  // certificate failed, or report_max_real asked for it.
  std::optional<double> max_real;
};

// a_closed: the 20-state loop (state layout of design.hpp), whose reference
// input enters the outer integrators as x_p' = p - P_ref; c_input: delta =
// c_input x. Samples k = 1..samples at t_k = k dt; samples must be a multiple
// of step_block.
// With stability_margin, check 2 is made first: the loop passes when powers
// of the transition matrix prove every eigenvalue to have real part below
// -stability_margin, or else when the largest real part (computed from the
// dominant eigenvalues of a power of the transition matrix, the Francis QR
// when that does not converge) is below it; a loop that fails gets
// computed = false and its max_real. Without it the caller must already
// know that a_closed is Hurwitz.
inline constexpr int step_block = 40;
StepCosts step_costs(const Eigen::Matrix<double, 20, 20>& a_closed,
                     const Eigen::Matrix<double, 4, 20>& c_input, double dt, int samples,
                     std::optional<double> stability_margin = std::nullopt,
                     bool report_max_real = false);

}  // namespace optbench::heli
