// Why this formulation (spec section 5, issue #3 speed target): with the
// reference constant over the experiment, the exact ZOH recursion
// x[k+1] = Phi x[k] + Gamma r has the solution x[k] = x_ss + Phi^k (x[0] - x_ss)
// with x_ss = -A^-1 B r (the ZOH steady state equals the continuous one, since
// Gamma = A^-1 (Phi - I) B). Splitting k = b s + j (block s, offset j = 1..b):
//   p[k] - x_ss,p = (rows p of Phi^j) * (Phi^{b s} e0),   e0 = -x_ss,
// so the positions of all three experiments over all 2000 samples are ONE
// product of the stacked rows [C_p Phi^1; ...; C_p Phi^b] (3b x 20) with the
// block start states [Phi^{bs} e0]_s (20 x 3*2000/b). The effort is a
// quadratic form per block: sum_j |d + C_d Phi^j s|^2 =
//   b |d|^2 + 2 d' (sum_j C_d Phi^j) s + s' (sum_j Phi^j' C_d' C_d Phi^j) s.
#include "problems/helicopter/simulation_kernel.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "problems/control/detail/kernels.hpp"

namespace optbench::heli {

namespace {
using M20 = Eigen::Matrix<double, 20, 20>;
using M20x3 = Eigen::Matrix<double, 20, 3>;
using M7x20 = Eigen::Matrix<double, 7, 20>;
using M4x20 = Eigen::Matrix<double, 4, 20>;
constexpr int n = 20;
constexpr int b = step_block;
constexpr int position_row = 11;
constexpr int integrator_row = 17;
}  // namespace

StepCosts step_costs(const M20& a_closed, const M4x20& c_input, double dt, int samples) {
  const int blocks = samples / b;
  const M20 phi = control::detail::expm<20>(a_closed * dt);

  // Steady states of the three unit steps: A x_ss = -B r, B r = -e_{17+i}.
  M20x3 unit = M20x3::Zero();
  for (int i = 0; i < 3; ++i) unit(integrator_row + i, i) = 1.0;
  const Eigen::PartialPivLU<M20> lu(a_closed);
  const M20x3 x_ss = lu.solve(unit);
  // ITAE offsets P_ref - x_ss,p (zero up to rounding for an integrating loop)
  // and steady-state inputs d = C_d x_ss.
  const Eigen::Matrix3d offset =
      Eigen::Matrix3d::Identity() - x_ss.middleRows<3>(position_row);
  const Eigen::Matrix<double, 4, 3> d = c_input * x_ss;

  // Rows [C_p; C_d] Phi^j, j = 1..b; C_p picks the position states.
  Eigen::Matrix<double, 3 * b, n> stacked_positions;
  Eigen::Matrix<double, 4, n> input_sum = Eigen::Matrix<double, 4, n>::Zero();
  M20 input_gram = M20::Zero();
  M7x20 rows;
  rows.topRows<3>() = Eigen::Matrix<double, 3, n>::Zero();
  for (int i = 0; i < 3; ++i) rows(i, position_row + i) = 1.0;
  rows.bottomRows<4>() = c_input;
  for (int j = 0; j < b; ++j) {
    rows = (rows * phi).eval();
    stacked_positions.middleRows<3>(3 * j) = rows.topRows<3>();
    input_sum += rows.bottomRows<4>();
    input_gram.noalias() += rows.bottomRows<4>().transpose() * rows.bottomRows<4>();
  }
  // Phi^b by repeated squaring.
  M20 phi_block = M20::Identity();
  {
    M20 power = phi;
    for (int e = b; e > 0; e >>= 1) {
      if (e & 1) phi_block = (phi_block * power).eval();
      if (e > 1) power = (power * power).eval();
    }
  }

  M20x3 start = -x_ss;
  double weighted_error = 0.0;  // sum_k k |error|, times dt^2 at the end
  double effort = 0.0;
  Eigen::Matrix<double, 3 * b, 3> positions;
  for (int s = 0; s < blocks; ++s) {
    positions.noalias() = stacked_positions * start;
    const double base = static_cast<double>(s) * b;
    for (int j = 0; j < b; ++j) {
      double row_error = 0.0;
      for (int e = 0; e < 3; ++e)
        for (int i = 0; i < 3; ++i) row_error += std::abs(offset(i, e) - positions(3 * j + i, e));
      weighted_error += (base + j + 1) * row_error;
    }
    for (int e = 0; e < 3; ++e) {
      const auto state = start.col(e);
      effort += b * d.col(e).squaredNorm() + 2.0 * d.col(e).dot(input_sum * state) +
                state.dot(input_gram * state);
    }
    start = (phi_block * start).eval();
  }
  return {weighted_error * dt * dt, effort * dt};
}

}  // namespace optbench::heli
