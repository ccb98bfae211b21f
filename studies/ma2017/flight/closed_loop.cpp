#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "../../../core/errors.hpp"

namespace optbench::heli::flight {

namespace {
constexpr int plant_states = State::state_count;  // 11
constexpr int col_p = plant_states;               // position block
constexpr int col_xi = col_p + 3;                 // inner integrators
constexpr int col_xp = col_xi + 3;                // outer integrators
constexpr int col_xhat = col_xp + 3;              // observer states
}  // namespace

ClosedLoop hover_closed_loop(const Matrix& plant_a, const Matrix& plant_b, const Design& design,
                             InnerFeedback feedback) {
  if (plant_a.rows() != plant_states || plant_a.cols() != plant_states || plant_b.rows() != 11 ||
      plant_b.cols() != 4)
    throw ConfigError("hover_closed_loop: plant must be 11x11 and 11x4");
  const bool observer = feedback == InnerFeedback::observer;
  if (observer && design.lqg.L.rows() != inner_states)
    throw ConfigError("hover_closed_loop: observer feedback needs a design with a Kalman gain");
  const int n = observer ? col_xhat + inner_states : col_xhat;

  // delta = D_state X + D_ref w, built row by row from the control laws.
  // Conversion unit at psi = 0: u~ = G_a^-1 u_out, u_out = -F [p; v; x_p].
  const Matrix g_inv_f = design.G_a.partialPivLu().solve(design.F_gain);  // 3 x 9
  Matrix u_tilde = Matrix::Zero(3, n);                                    // [col phi_r theta_r]
  u_tilde.middleCols(col_p, 3) = -g_inv_f.leftCols(3);
  u_tilde.middleCols(State::u, 3) = -g_inv_f.middleCols(3, 3);  // v = [u v w] at psi = 0
  u_tilde.middleCols(col_xp, 3) = -g_inv_f.rightCols(3);

  Matrix delta = Matrix::Zero(4, n);
  delta.row(0) = u_tilde.row(0);
  Matrix u_in = Matrix::Zero(3, n);
  if (observer) {
    u_in.middleCols(col_xhat, inner_states) = -design.K_x;
  } else {
    for (int j = 0; j < inner_states; ++j) u_in.col(inner_state_index[j]) = -design.K_x.col(j);
  }
  u_in.middleCols(col_xi, 3) -= design.K_i;
  delta.bottomRows(3) = u_in;

  Matrix selector_in = Matrix::Zero(inner_states, n);  // x_in out of X
  for (int j = 0; j < inner_states; ++j) selector_in(j, inner_state_index[j]) = 1.0;

  control::StateSpace s;
  s.A = Matrix::Zero(n, n);
  s.B = Matrix::Zero(n, 4);
  s.A.topRows(plant_states) = plant_b * delta;
  s.A.topLeftCorner(plant_states, plant_states) += plant_a;
  s.A.block(col_p, State::u, 3, 3) = Matrix::Identity(3, 3);  // p-dot = [u v w] at psi = 0
  // x_i-dot = y_in - [phi_r theta_r psi_r]
  s.A.middleRows(col_xi, 3) = design.plant.C * selector_in;
  s.A.row(col_xi + 0) -= u_tilde.row(1);
  s.A.row(col_xi + 1) -= u_tilde.row(2);
  s.B(col_xi + 2, 3) = -1.0;
  // x_p-dot = p - P_ref
  s.A.block(col_xp, col_p, 3, 3) = Matrix::Identity(3, 3);
  s.B.block(col_xp, 0, 3, 3) = -Matrix::Identity(3, 3);
  if (observer) {
    // x_hat-dot = A_in x_hat + B_in u_in + b_col col + L (y_in - C_in x_hat); the
    // collective is a known command, so the observer is told about it.
    Matrix xhat_only = Matrix::Zero(inner_states, n);
    xhat_only.middleCols(col_xhat, inner_states) = Matrix::Identity(inner_states, inner_states);
    s.A.middleRows(col_xhat, inner_states) =
        (design.plant.A - design.lqg.L * design.plant.C) * xhat_only + design.plant.B * u_in +
        design.plant.b_col * delta.row(0) + design.lqg.L * design.plant.C * selector_in;
  }
  s.C = Matrix::Zero(18, n);
  s.C.block(0, col_p, 3, 3) = Matrix::Identity(3, 3);
  s.C.middleRows(3, 4) = delta;
  s.C.block(7, 0, plant_states, plant_states) = Matrix::Identity(plant_states, plant_states);
  s.D = Matrix::Zero(18, 4);
  return {s, feedback};
}

StepTrace simulate_step(const ClosedLoop& loop, const Eigen::Vector4d& reference, double duration,
                        double dt) {
  const auto steps = static_cast<int>(std::lround(duration / dt));
  const control::DiscreteSystem d = control::c2d_zoh(loop.system.A, loop.system.B, dt);
  const control::Vector forcing = d.Gamma * reference;
  control::Vector x = control::Vector::Zero(loop.system.A.rows());
  StepTrace trace;
  trace.dt = dt;
  trace.outputs.resize(steps + 1, loop.system.C.rows());
  trace.outputs.row(0) = (loop.system.C * x + loop.system.D * reference).transpose();
  for (int k = 1; k <= steps; ++k) {
    x = d.Phi * x + forcing;
    trace.outputs.row(k) = (loop.system.C * x + loop.system.D * reference).transpose();
  }
  return trace;
}

double step_cost(const ClosedLoop& loop, double l1, double l2) {
  const double max_real = control::max_real_eigenvalue(loop.system.A);
  if (!std::isfinite(max_real)) return unstable_cost_scale * 10.0;
  if (max_real >= -1e-6) return unstable_cost_scale * (1.0 + std::max(0.0, max_real));
  constexpr double dt = 0.01;
  constexpr int steps = 2000;
  const control::DiscreteSystem d = control::c2d_zoh(loop.system.A, loop.system.B, dt);
  const Matrix c_p = loop.system.C.middleRows(output_position, 3);
  const Matrix c_delta = loop.system.C.middleRows(output_input, 4);
  double total = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector4d reference = Eigen::Vector4d::Zero();
    reference(axis) = 1.0;
    const control::Vector forcing = d.Gamma * reference;
    control::Vector x = control::Vector::Zero(loop.system.A.rows());
    for (int k = 1; k <= steps; ++k) {
      x = d.Phi * x + forcing;
      const double t = k * dt;
      const control::Vector error = reference.head<3>() - c_p * x;
      const control::Vector delta = c_delta * x;
      total += dt * (l1 * t * error.lpNorm<1>() + l2 * delta.squaredNorm());
    }
  }
  if (!std::isfinite(total)) return unstable_cost_scale * 10.0;
  return total;
}

StepMetrics step_metrics(const StepTrace& trace, int axis, double size) {
  const Eigen::Index rows = trace.outputs.rows();
  const int column = axis < 3 ? output_position + axis : output_state + State::psi;
  const control::Vector y = trace.outputs.col(column) / size;
  StepMetrics m;
  m.overshoot_percent = std::max(0.0, (y.maxCoeff() - 1.0) * 100.0);
  double t10 = std::numeric_limits<double>::infinity();
  double t90 = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < rows; ++k) {
    if (y(k) >= 0.1 && !std::isfinite(t10)) t10 = static_cast<double>(k) * trace.dt;
    if (y(k) >= 0.9 && !std::isfinite(t90)) {
      t90 = static_cast<double>(k) * trace.dt;
      break;
    }
  }
  m.rise_time = t90 - t10;
  m.settling_time = std::numeric_limits<double>::infinity();
  if (std::abs(y(rows - 1) - 1.0) <= 0.02) {
    m.settling_time = 0.0;
    for (Eigen::Index k = rows - 1; k >= 0; --k)
      if (std::abs(y(k) - 1.0) > 0.02) {
        m.settling_time = static_cast<double>(k + 1) * trace.dt;
        break;
      }
  }
  for (int other = 0; other < 3; ++other) {
    if (other == axis) continue;
    m.peak_cross_position =
        std::max(m.peak_cross_position,
                 trace.outputs.col(output_position + other).cwiseAbs().maxCoeff() / size);
  }
  if (axis != 3)
    m.peak_cross_heading =
        trace.outputs.col(output_state + State::psi).cwiseAbs().maxCoeff() / size;
  return m;
}

}  // namespace optbench::heli::flight
