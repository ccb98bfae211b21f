#include "noise_objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace optbench::heli {

namespace {
constexpr double deg = M_PI / 180.0;
constexpr double inf = std::numeric_limits<double>::infinity();
// Closed-loop states the controller reads as measurements, in the order of
// the noise channels: p (N E D), v (u v w), phi, theta, psi.
constexpr std::array<int, 9> measured_state = {
    position_offset, position_offset + 1, position_offset + 2, State::u,  State::v,
    State::w,        State::phi,          State::theta,        State::psi};
}  // namespace

control::Matrix noise_input_matrix(const Model& model, const Design& design) {
  // Open loop (no controller): plant A and the kinematics p' = v at psi = 0.
  control::Matrix a_open = control::Matrix::Zero(closed_loop_states, closed_loop_states);
  a_open.topLeftCorner(11, 11) = model.a_matrix();
  a_open.block(position_offset, State::u, 3, 3).setIdentity();
  const control::Matrix controller_part = design.A_closed - a_open;
  control::Matrix b_n(closed_loop_states, 9);
  for (int j = 0; j < 9; ++j)
    b_n.col(j) = controller_part.col(measured_state[static_cast<std::size_t>(j)]);
  return b_n;
}

double noise_h2(const Model& model, const Design& design, const NoiseLevels& noise) {
  if (design.status != DesignStatus::ok || !design.stable) return inf;
  const control::Matrix b_n = noise_input_matrix(model, design);
  // Outputs z = [delta (4); phi; theta; psi]; delta = C_input x reads the
  // measured states too, so its noise feedthrough is C_input E_meas.
  control::Matrix c_z = control::Matrix::Zero(7, closed_loop_states);
  c_z.topRows(4) = design.C_input;
  c_z(4, State::phi) = 1;
  c_z(5, State::theta) = 1;
  c_z(6, State::psi) = 1;
  control::Matrix d_z = control::Matrix::Zero(7, 9);
  for (int j = 0; j < 9; ++j)
    d_z.block(0, j, 4, 1) = design.C_input.col(measured_state[static_cast<std::size_t>(j)]);
  const double gps_hold = 1.0 / (noise.gps_rate_hz * noise.dt);  // steps per GPS sample
  Eigen::Matrix<double, 9, 1> w;
  for (int i = 0; i < 3; ++i) {
    w(i) = noise.gps_position_sigma * noise.gps_position_sigma * gps_hold;
    w(3 + i) = noise.gps_velocity_sigma * noise.gps_velocity_sigma * gps_hold;
  }
  w(6) = w(7) = std::pow(noise.attitude_sigma_deg * deg, 2);
  w(8) = std::pow(noise.heading_sigma_deg * deg, 2);

  const control::DiscreteSystem sys = control::c2d_zoh(design.A_closed, b_n, noise.dt);
  // Smith doubling: P = sum_k Phi^k Q Phi'^k with Q = Gam W Gam'.
  control::Matrix a_k = sys.Phi;
  control::Matrix p = sys.Gamma * w.asDiagonal() * sys.Gamma.transpose();
  for (int it = 0; it < 64; ++it) {
    const control::Matrix term = a_k * p * a_k.transpose();
    p += term;
    if (!(p.allFinite())) return inf;
    if (term.norm() <= 1e-14 * p.norm()) break;
    a_k = a_k * a_k;
  }
  const double h2sq =
      (c_z * p * c_z.transpose()).trace() + (d_z * w.asDiagonal() * d_z.transpose()).trace();
  return std::isfinite(h2sq) && h2sq >= 0 ? std::sqrt(h2sq) : inf;
}

std::vector<control::LoopMargins> plant_input_loop_margins(const Model& model, const Design& design,
                                                           int points, double log10_lo,
                                                           double log10_hi) {
  // Input sensitivity S = I + C_input (sI - A_closed)^-1 B_u: channel i's
  // loop with the other three closed has S_ii = 1 / (1 + l_i).
  control::Matrix b_u = control::Matrix::Zero(closed_loop_states, 4);
  b_u.topRows(11) = model.b_matrix();
  control::MarginGrid grid;
  grid.log10_lo = log10_lo;
  grid.log10_hi = log10_hi;
  grid.points = points;
  const Eigen::VectorXcd& eig = design.closed_loop_eigenvalues;
  for (Eigen::Index k = 0; k < eig.size(); ++k)
    if (eig(k).imag() > 0.0) grid.extra_frequencies.push_back(std::abs(eig(k)));
  return control::loop_at_a_time_margins(design.A_closed, b_u, design.C_input, grid);
}

PlantInputMargins plant_input_margins(const Model& model, const Design& design, int points) {
  PlantInputMargins out{inf, inf, inf, inf, inf};
  for (const control::LoopMargins& m : plant_input_loop_margins(model, design, points)) {
    out.gain_margin_db = std::min({out.gain_margin_db, m.gain_upper_db(), -m.gain_lower_db()});
    out.phase_margin_deg = std::min(out.phase_margin_deg, m.phase_margin_deg);
    if (m.disk.alpha < out.disk_alpha) {
      out.disk_alpha = m.disk.alpha;
      out.disk_gain_margin_db =
          std::isfinite(m.disk.gain_upper) ? 20.0 * std::log10(m.disk.gain_upper) : inf;
      out.disk_phase_margin_deg = m.disk.phase_margin_deg;
    }
  }
  return out;
}

double heading_turn_error_deg(const Design& design, const HeadingTurn& turn) {
  if (design.status != DesignStatus::ok || !design.stable) return inf;
  // psi_r enters the heading integrator only: x_i3' = psi - psi_r.
  control::Matrix b_r = control::Matrix::Zero(closed_loop_states, 1);
  b_r(inner_integrator_offset + 2, 0) = -1.0;
  const control::DiscreteSystem sys = control::c2d_zoh(design.A_closed, b_r, turn.dt);
  using M20 = Eigen::Matrix<double, closed_loop_states, closed_loop_states>;
  using V20 = Eigen::Matrix<double, closed_loop_states, 1>;
  const M20 phi = sys.Phi;
  const V20 gamma = sys.Gamma.col(0);
  const double angle = turn.angle_deg * deg, rate = turn.rate_deg_s * deg;
  const auto steps =
      static_cast<int>(std::ceil((turn.angle_deg / turn.rate_deg_s + turn.hold_s) / turn.dt));
  V20 x = V20::Zero();
  double worst = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double ref = std::min(angle, rate * turn.dt * k);  // held over the step, as flown
    worst = std::max(worst, std::abs(x(State::psi) - ref));
    x = phi * x + gamma * ref;
  }
  return x.allFinite() && std::isfinite(worst) ? worst / deg : inf;
}

RobustTerms robust_terms(const Model& model, const Weights& weights,
                         const RobustObjectiveOptions& options) {
  RobustTerms t;
  if (!options.active()) return t;
  const Design d = design_controller(model, weights);
  if (d.status != DesignStatus::ok || !d.stable) return t;  // F already penalised
  if (options.noise_weight > 0) {
    t.h2 = noise_h2(model, d, options.noise);
    t.added += std::isfinite(t.h2) ? options.noise_weight * t.h2 : instability_penalty;
  }
  if (options.max_heading_error_deg > 0) {
    t.heading_error_deg = heading_turn_error_deg(d, options.turn);
    if (std::isfinite(t.heading_error_deg)) {
      t.heading_shortfall = std::max(0.0, t.heading_error_deg - options.max_heading_error_deg) /
                            options.max_heading_error_deg;
      t.added += options.margin_penalty * t.heading_shortfall;
    } else {
      t.added += instability_penalty;
    }
  }
  if (options.margins_active()) {
    t.margins = plant_input_margins(model, d, options.margin_points);
    if (options.min_disk_margin_db > 0)
      t.margin_shortfall +=
          std::max(0.0, options.min_disk_margin_db - t.margins.disk_gain_margin_db) /
          options.min_disk_margin_db;
    if (options.min_gain_margin_db > 0)
      t.margin_shortfall += std::max(0.0, options.min_gain_margin_db - t.margins.gain_margin_db) /
                            options.min_gain_margin_db;
    if (options.min_phase_margin_deg > 0)
      t.margin_shortfall +=
          std::max(0.0, options.min_phase_margin_deg - t.margins.phase_margin_deg) /
          options.min_phase_margin_deg;
    t.added += options.margin_penalty * t.margin_shortfall;
  }
  return t;
}

}  // namespace optbench::heli
