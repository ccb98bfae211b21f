#include "design.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "../../control/kernels.hpp"
#include "../../core/errors.hpp"
#include "simulation_kernel.hpp"

namespace optbench::heli {

namespace {
namespace ck = control::kernels;

using M3 = Eigen::Matrix3d;
using M9 = Eigen::Matrix<double, 9, 9>;
using M9x3 = Eigen::Matrix<double, 9, 3>;
using M3x9 = Eigen::Matrix<double, 3, 9>;
using M11 = Eigen::Matrix<double, 11, 11>;
using M11x3 = Eigen::Matrix<double, 11, 3>;
using M3x11 = Eigen::Matrix<double, 3, 11>;
using M20 = Eigen::Matrix<double, 20, 20>;
using M20x3 = Eigen::Matrix<double, 20, 3>;
using M4x20 = Eigen::Matrix<double, 4, 20>;

// x_in = [theta phi q p a_s b_s r psi] are plant states 3..10 in this order;
// u_in = [lat lon ped] are inputs 1..3 (DEFINITION.md section 2).
constexpr int inner_first_state = theta;
constexpr int inner_first_input = lat;

constexpr int samples = 2000;  // k = 1..2000 (DEFINITION.md section 5)
constexpr double sample_time = 0.01;

// Plant and design-model matrices that depend on the model only.
struct PlantMatrices {
  Model::StateMatrix a;
  Model::InputMatrix b;
  M11 a_bar;    // [A_in 0; C_in 0]
  M11x3 b_bar;  // [B_in; 0]
  M9 a_outer;   // p' = v, v' = a, x_p' = p
  M9x3 b_outer;
  M3x11 c_g;  // body acceleration rows u', v', w' on [x_in; x_i], velocity terms dropped
  Eigen::Vector3d d_g_col;  // their delta_col column
  M11x3 b_tilde;            // inputs [col phi_r theta_r] of the closed inner loop

  explicit PlantMatrices(const Model& model) : a(model.a_matrix()), b(model.b_matrix()) {
    a_bar.setZero();
    a_bar.topLeftCorner<8, 8>() = a.block<8, 8>(inner_first_state, inner_first_state);
    // C_in: y_in = [phi theta psi], x_in positions 1, 0, 7.
    a_bar(8, 1) = 1.0;
    a_bar(9, 0) = 1.0;
    a_bar(10, 7) = 1.0;
    b_bar.setZero();
    b_bar.topRows<8>() = b.block<8, 3>(inner_first_state, inner_first_input);

    a_outer.setZero();
    b_outer.setZero();
    for (int i = 0; i < 3; ++i) {
      a_outer(i, 3 + i) = 1.0;
      a_outer(6 + i, i) = 1.0;
      b_outer(3 + i, i) = 1.0;
    }

    c_g.setZero();
    c_g.leftCols<8>() = a.block<3, 8>(u, inner_first_state);
    d_g_col = b.block<3, 1>(u, col);
    b_tilde.setZero();
    b_tilde.block<8, 1>(0, 0) = b.block<8, 1>(inner_first_state, col);
    b_tilde(8, 1) = -1.0;  // phi_r enters the phi integrator: x_i1' = phi - phi_r
    b_tilde(9, 2) = -1.0;  // theta_r enters the theta integrator
  }
};

// Stabilising Riccati solution with the checks of DEFINITION.md section 5, check 1:
// solver status, finite P, accurate residual, A - B K Hurwitz.
template <int N>
bool stabilising_riccati(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, 3>& b,
                         const Eigen::Matrix<double, N, N>& q, double input_weight,
                         Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, 3, N>& gain,
                         double& residual, double& max_real, std::string* why) {
  const M3 r = M3::Identity() * input_weight;
  Eigen::Matrix<double, N, N> g;
  int iterations = 0;
  const auto status = ck::care_sign_function<N, 3>(a, b, q, r, p, g, iterations);
  if (status != ck::CareStatus::ok) {
    if (why)
      *why = "sign-function Riccati solver failed (status " +
             std::to_string(static_cast<int>(status)) + ")";
    return false;
  }
  residual = ck::care_relative_residual<N>(a, g, q, p);
  for (int step = 0; step < 3 && residual > control::care_refine_above; ++step) {
    Eigen::MatrixXd refined = p;
    if (!ck::newton_kleinman_step(a, g, q, refined)) break;
    const Eigen::Matrix<double, N, N> candidate = 0.5 * (refined + refined.transpose());
    const double candidate_residual = ck::care_relative_residual<N>(a, g, q, candidate);
    if (!(candidate_residual < residual)) break;
    p = candidate;
    residual = candidate_residual;
  }
  if (!p.allFinite() || !(residual <= control::care_accept_below)) {
    if (why)
      *why = "Riccati solution not finite or inaccurate (relative residual " +
             std::to_string(residual) + ")";
    return false;
  }
  gain.noalias() = b.transpose().lazyProduct(p);
  gain /= input_weight;
  const Eigen::Matrix<double, N, N> closed = a - b.lazyProduct(gain);
  // The hot path (why == nullptr) only needs "Hurwitz or not": a proof from
  // powers of closed's Cayley transform is cheaper than the eigenvalues, which are
  // computed when it fails and whenever a diagnosis is wanted.
  if (!why && ck::proves_hurwitz<N>(closed)) {
    max_real = -std::numeric_limits<double>::infinity();  // not computed
    return true;
  }
  max_real = ck::max_real_eigenvalue<N>(closed);
  if (!(max_real < 0.0)) {
    if (why)
      *why = "Riccati solution not stabilising (max Re eig = " + std::to_string(max_real) + ")";
    return false;
  }
  return true;
}

// The outer LQI of DEFINITION.md section 3 in closed form. Its design model is three
// identical decoupled chains x_p' = p, p' = v, v' = a (one per NED axis) with
// Q = q on x_p and R = r, so the 9-state Riccati equation splits into three
// 3-state ones with a known solution: the symmetric root locus
// 1 + (q/r) G(-s) G(s) = 0, G = 1/s^3, puts the optimal poles on the
// 3rd-order Butterworth pattern of radius w = (q/r)^(1/6), i.e. the closed
// loop s^3 + 2w s^2 + 2w^2 s + w^3 (the symmetric root locus and Butterworth
// pole patterns of the optimal regulator: Kwakernaak & Sivan, "Linear Optimal
// Control Systems", Wiley 1972, chapter 3). Solving the six scalar Riccati
// equations of the chain (x_p, p, v) for that gain gives (our derivation)
//   P = r [2w^5 2w^4 w^3; 2w^4 3w^3 2w^2; w^3 2w^2 2w],  a = -(P_{v,:}/r) x.
// Exact (no iteration), and the closed loop is stable for every finite w > 0.
// The general solver is checked against it in tests/problems/helicopter.
// Returns false when the weights give no finite positive radius.
bool outer_lqi_closed_form(double n_north, double n_east, double n_down, double input_weight, M9& p,
                           M3x9& gain) {
  p.setZero();
  gain.setZero();
  const double axis_weights[3] = {n_north, n_east, n_down};
  // State order of x_bar_p = [p (0..2) v (3..5) x_p (6..8)].
  for (int axis = 0; axis < 3; ++axis) {
    const double w = std::pow(axis_weights[axis] / input_weight, 1.0 / 6.0);
    const double r = input_weight;
    const double w2 = w * w, w3 = w2 * w, w4 = w3 * w, w5 = w4 * w;
    if (!(w > 0.0) || !std::isfinite(w5 * r) || !std::isfinite(w5)) return false;
    const int ip = axis, iv = 3 + axis, ix = 6 + axis;
    p(ix, ix) = 2.0 * r * w5;
    p(ix, ip) = p(ip, ix) = 2.0 * r * w4;
    p(ix, iv) = p(iv, ix) = r * w3;
    p(ip, ip) = 3.0 * r * w3;
    p(ip, iv) = p(iv, ip) = 2.0 * r * w2;
    p(iv, iv) = 2.0 * r * w;
    gain(axis, ip) = 2.0 * w2;
    gain(axis, iv) = 2.0 * w;
    gain(axis, ix) = w3;
  }
  return true;
}

// Everything of the design chain in fixed-size storage.
struct Core {
  DesignStatus status = DesignStatus::ok;
  M11 p_inner = M11::Zero();
  M3x11 k = M3x11::Zero();
  double inner_residual = 0.0, inner_max_real = 0.0;
  M9 p_outer = M9::Zero();
  M3x9 f_gain = M3x9::Zero();
  double outer_residual = 0.0, outer_max_real = 0.0;
  M3 g_a = M3::Zero();
  double g_a_condition = 0.0;
  M20 a_closed = M20::Zero();
  M4x20 c_input = M4x20::Zero();
};

// DEFINITION.md sections 2-4 and the closed loop of section 5. `why` may be null.
void design_core(const PlantMatrices& plant, const Weights& weights, Core& c, std::string* why) {
  const auto& n = weights.n;
  M11 q_inner = M11::Zero();
  q_inner(8, 8) = n[0];
  q_inner(9, 9) = n[1];
  q_inner(10, 10) = n[2];
  if (!stabilising_riccati<11>(plant.a_bar, plant.b_bar, q_inner, n[3], c.p_inner, c.k,
                               c.inner_residual, c.inner_max_real, why)) {
    c.status = DesignStatus::inner_riccati_failed;
    return;
  }
  if (!outer_lqi_closed_form(n[4], n[5], n[6], n[7], c.p_outer, c.f_gain)) {
    c.status = DesignStatus::outer_riccati_failed;
    if (why)
      *why = "outer Riccati solution not finite (n5..n8 = " + std::to_string(n[4]) + ", " +
             std::to_string(n[5]) + ", " + std::to_string(n[6]) + ", " + std::to_string(n[7]) + ")";
    return;
  }

  // Conversion unit (DEFINITION.md section 4): G_a = -C_g A_k^-1 B_tilde + D_g.
  const M11 a_k = plant.a_bar - plant.b_bar.lazyProduct(c.k);
  const M11x3 response = ck::solve_general<11, 3>(a_k, plant.b_tilde);
  c.g_a.noalias() = -plant.c_g * response;
  c.g_a.col(0) += plant.d_g_col;
  const Eigen::JacobiSVD<M3> svd(c.g_a);
  const auto& sv = svd.singularValues();
  c.g_a_condition = sv(2) > 0.0 ? sv(0) / sv(2) : std::numeric_limits<double>::infinity();
  if (!c.g_a.allFinite() || !(c.g_a_condition <= 1e12)) {
    c.status = DesignStatus::conversion_singular;
    if (why)
      *why =
          "conversion unit G_a singular (condition number " + std::to_string(c.g_a_condition) + ")";
    return;
  }
  // u_tilde = G_a^-1 u_out = -(G_a^-1 F) x_bar_p, x_bar_p = [p v x_p], psi = 0.
  const M3x9 k_outer = Eigen::PartialPivLU<M3>(c.g_a).solve(c.f_gain);

  // Columns of the 20-state vector that make up x_bar_p = [p v x_p].
  static constexpr int outer_columns[9] = {11, 12, 13, u, v, w, 17, 18, 19};
  M4x20& ci = c.c_input;
  ci.setZero();
  for (int j = 0; j < 9; ++j) ci(0, outer_columns[j]) = -k_outer(0, j);  // delta_col = u_tilde_1
  ci.block<3, 8>(1, inner_first_state) = -c.k.leftCols<8>();
  ci.block<3, 3>(1, inner_integrator_offset) = -c.k.rightCols<3>();

  M20& a = c.a_closed;
  a.setZero();
  a.topLeftCorner<11, 11>() = plant.a;
  a.topRows<11>().noalias() += plant.b.lazyProduct(ci);
  for (int i = 0; i < 3; ++i) {
    a(position_offset + i, u + i) = 1.0;                        // p' = [u v w] at psi = 0
    a(outer_integrator_offset + i, position_offset + i) = 1.0;  // x_p' = p - P_ref
  }
  // x_i' = [phi - phi_r, theta - theta_r, psi - 0], phi_r = u_tilde_2, theta_r = u_tilde_3.
  a(inner_integrator_offset + 0, phi) = 1.0;
  a(inner_integrator_offset + 1, theta) = 1.0;
  a(inner_integrator_offset + 2, psi) = 1.0;
  for (int j = 0; j < 9; ++j) {
    a(inner_integrator_offset + 0, outer_columns[j]) += k_outer(1, j);
    a(inner_integrator_offset + 1, outer_columns[j]) += k_outer(2, j);
  }
}

Fitness penalised(Fitness::Outcome outcome, double max_real) {
  Fitness out;
  out.outcome = outcome;
  out.stable = false;
  out.max_real_eig = max_real;
  out.max_real_eig_computed = outcome == Fitness::Outcome::unstable;
  out.f = outcome == Fitness::Outcome::design_failed
              ? design_failure_penalty
              : instability_penalty * (1.0 + std::max(0.0, max_real));
  if (!std::isfinite(out.f)) out.f = design_failure_penalty;  // max_real overflowed
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------

Weights Weights::from_exponents(const VectorRef& z) {
  if (z.size() != 8)
    throw ConfigError("helicopter weights: expected 8 exponents z1..z8, got " +
                      std::to_string(z.size()));
  Weights w;
  for (int i = 0; i < 8; ++i) w.n[static_cast<std::size_t>(i)] = std::pow(10.0, z(i));
  return w;
}

Weights Weights::from_exponents(const std::array<double, 8>& z) {
  const Eigen::Map<const Eigen::VectorXd> exponents(z.data(), 8);
  return from_exponents(exponents);
}

Weights Weights::from_values(const VectorRef& n) {
  if (n.size() != 8)
    throw ConfigError("helicopter weights: expected 8 weights n1..n8, got " +
                      std::to_string(n.size()));
  Weights w;
  for (int i = 0; i < 8; ++i) {
    if (!(n(i) > 0.0) || !std::isfinite(n(i)))
      throw ConfigError("helicopter weights: n" + std::to_string(i + 1) + " = " +
                        std::to_string(n(i)) + " must be positive and finite");
    w.n[static_cast<std::size_t>(i)] = n(i);
  }
  return w;
}

std::string to_string(DesignStatus status) {
  switch (status) {
    case DesignStatus::ok: return "ok";
    case DesignStatus::inner_riccati_failed: return "inner Riccati equation failed";
    case DesignStatus::outer_riccati_failed: return "outer Riccati equation failed";
    case DesignStatus::conversion_singular: return "conversion unit G_a singular";
  }
  return "unknown";
}

Design design_controller(const Model& model, const Weights& weights) {
  const PlantMatrices plant(model);
  Core core;
  Design d;
  try {
    design_core(plant, weights, core, &d.failure);
  } catch (const std::exception& e) {
    core.status = DesignStatus::inner_riccati_failed;
    d.failure = e.what();
  }
  d.status = core.status;
  d.weights = weights;
  d.plant = inner_design_plant(model);
  if (core.status == DesignStatus::ok || core.status == DesignStatus::conversion_singular) {
    // Diagnostics of the closed-form outer solution (not needed by the fitness).
    M9 q_outer = M9::Zero();
    for (int i = 0; i < 3; ++i) q_outer(6 + i, 6 + i) = weights.n[static_cast<std::size_t>(4 + i)];
    const M9 g_outer = plant.b_outer * plant.b_outer.transpose() / weights.n[7];
    core.outer_residual =
        ck::care_relative_residual<9>(plant.a_outer, g_outer, q_outer, core.p_outer);
    const M9 closed = plant.a_outer - plant.b_outer * core.f_gain;
    core.outer_max_real = ck::max_real_eigenvalue<9>(closed);
  }
  d.A_bar = plant.a_bar;
  d.B_bar = plant.b_bar;
  d.K = core.k;
  d.K_x = core.k.leftCols<8>();
  d.K_i = core.k.rightCols<3>();
  d.P_inner = core.p_inner;
  d.inner_residual = core.inner_residual;
  d.inner_max_real = core.inner_max_real;
  d.F_gain = core.f_gain;
  d.P_outer = core.p_outer;
  d.outer_residual = core.outer_residual;
  d.outer_max_real = core.outer_max_real;
  d.G_a = core.g_a;
  d.G_a_condition = core.g_a_condition;
  if (d.status != DesignStatus::ok) return d;
  d.A_closed = core.a_closed;
  d.B_closed = control::Matrix::Zero(20, 3);
  for (int i = 0; i < 3; ++i) d.B_closed(outer_integrator_offset + i, i) = -1.0;
  d.C_input = core.c_input;
  d.closed_loop_eigenvalues = control::eigenvalues(d.A_closed);
  d.max_real_eig = d.closed_loop_eigenvalues.real().maxCoeff();
  d.stable = d.max_real_eig < -stability_margin;
  return d;
}

// ---------------------------------------------------------------------------

struct FitnessEvaluator::Prepared {
  Model model;
  FitnessOptions options;
  PlantMatrices plant;
  Prepared(const Model& m, FitnessOptions o) : model(m), options(o), plant(m) {}
};

FitnessEvaluator::FitnessEvaluator(const Model& model, FitnessOptions options)
    : prepared_(std::make_unique<Prepared>(model, options)) {
  if (!std::isfinite(options.l1) || !std::isfinite(options.l2) || options.l1 < 0.0 ||
      options.l2 < 0.0)
    throw ConfigError("helicopter fitness: l1 = " + std::to_string(options.l1) +
                      ", l2 = " + std::to_string(options.l2) + " must be finite and >= 0");
}
FitnessEvaluator::~FitnessEvaluator() = default;
FitnessEvaluator::FitnessEvaluator(FitnessEvaluator&&) noexcept = default;
FitnessEvaluator& FitnessEvaluator::operator=(FitnessEvaluator&&) noexcept = default;
const Model& FitnessEvaluator::model() const { return prepared_->model; }
const FitnessOptions& FitnessEvaluator::options() const { return prepared_->options; }

Fitness FitnessEvaluator::evaluate(const Weights& weights, FitnessDetail detail) const {
  try {
    Core core;
    design_core(prepared_->plant, weights, core, nullptr);
    if (core.status != DesignStatus::ok) return penalised(Fitness::Outcome::design_failed, 0.0);

    // DEFINITION.md section 5, check 2, inside step_costs: most stable loops
    // are proved stable by powers of the transition matrix; the others, and
    // every loop when the caller wants max_real_eig, get the largest real
    // part of their eigenvalues from the dominant eigenvalues of those
    // powers (the Francis QR of all 20 when that does not converge). Both
    // details run the same computation, so they give the same F.
    const StepCosts costs = step_costs(core.a_closed, core.c_input, sample_time, samples,
                                       stability_margin, detail == FitnessDetail::with_eigenvalues);
    if (!costs.computed) return penalised(Fitness::Outcome::unstable, *costs.max_real);
    Fitness out;
    if (costs.max_real) {
      out.max_real_eig = *costs.max_real;
      out.max_real_eig_computed = true;
    }
    out.itae = costs.itae;
    out.effort = costs.effort;
    out.f = prepared_->options.l1 * out.itae + prepared_->options.l2 * out.effort;
    out.stable = true;
    if (!std::isfinite(out.f)) return penalised(Fitness::Outcome::design_failed, 0.0);
    return out;
  } catch (const std::exception&) {
    // Any numerical failure becomes the design-failure penalty (F stays finite).
    return penalised(Fitness::Outcome::design_failed, 0.0);
  }
}

Fitness evaluate_fitness(const Model& model, const Weights& weights, const FitnessOptions& options,
                         FitnessDetail detail) {
  return FitnessEvaluator(model, options).evaluate(weights, detail);
}

// ---------------------------------------------------------------------------

StepResponse simulate_step(const Design& design, int axis, double duration, double dt) {
  if (design.status != DesignStatus::ok)
    throw NumericalError("simulate_step: design failed: " + design.failure);
  if (axis < 0 || axis > 2) throw ConfigError("simulate_step: axis = " + std::to_string(axis));
  const int count = static_cast<int>(std::lround(duration / dt));
  const auto discrete = control::c2d_zoh(design.A_closed, design.B_closed, dt);
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  reference(axis) = 1.0;
  const control::Vector drive = discrete.Gamma * reference;
  StepResponse out;
  out.time.resize(count + 1);
  out.states.resize(20, count + 1);
  out.inputs.resize(4, count + 1);
  control::Vector x = control::Vector::Zero(20);
  for (int k = 0; k <= count; ++k) {
    out.time(k) = k * dt;
    out.states.col(k) = x;
    out.inputs.col(k) = design.C_input * x;
    x = (discrete.Phi * x + drive).eval();
  }
  return out;
}

Fitness fitness_by_simulation(const Design& design, const FitnessOptions& options) {
  Fitness out;
  out.max_real_eig = design.max_real_eig;
  out.stable = design.stable;
  if (design.status != DesignStatus::ok) return penalised(Fitness::Outcome::design_failed, 0.0);
  if (!design.stable) return penalised(Fitness::Outcome::unstable, design.max_real_eig);
  for (int axis = 0; axis < 3; ++axis) {
    const StepResponse s = simulate_step(design, axis, samples * sample_time, sample_time);
    for (int k = 1; k <= samples; ++k) {
      double error = 0.0;
      for (int i = 0; i < 3; ++i)
        error += std::abs((i == axis ? 1.0 : 0.0) - s.states(position_offset + i, k));
      out.itae += sample_time * s.time(k) * error;
      out.effort += sample_time * s.inputs.col(k).squaredNorm();
    }
  }
  out.f = options.l1 * out.itae + options.l2 * out.effort;
  return out;
}

// ---------------------------------------------------------------------------

InnerPlant inner_design_plant(const Model& model) {
  const PlantMatrices plant(model);
  InnerPlant out;
  out.A = plant.a_bar.topLeftCorner<inner_states, inner_states>();
  out.B = plant.b_bar.topRows<inner_states>();
  out.C = plant.a_bar.bottomLeftCorner<3, inner_states>();
  out.b_col = plant.b_tilde.block<inner_states, 1>(0, 0);
  return out;
}

control::StateSpace InnerPlant::system() const { return {A, B, C, control::Matrix::Zero(3, 3)}; }

control::StateSpace inner_plant(const Model& model) { return inner_design_plant(model).system(); }

control::StateSpace target_loop(const Design& design) {
  return {design.A_bar, design.B_bar, design.K, control::Matrix::Zero(3, 3)};
}

Design design_lqg(const Model& model, const Weights& weights, double rho) {
  Design design = design_controller(model, weights);
  if (design.status != DesignStatus::ok)
    throw NumericalError("controller design failed (" + to_string(design.status) +
                         "): " + design.failure);
  if (rho > 0.0) design.lqg = lqg_controller(design, rho);
  return design;
}

LqgController lqg_controller(const Design& design, double rho) {
  if (design.K.size() == 0 || design.status == DesignStatus::inner_riccati_failed)
    throw NumericalError("lqg_controller: the inner design failed: " + design.failure);
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw ConfigError("lqg_controller: rho = " + std::to_string(rho) + " must be positive");
  const InnerPlant& g = design.plant;
  LqgController out;
  out.rho = rho;
  // Noise at the plant input (G = B_in), Q_f = rho I, R_f = I (DEFINITION.md section 6).
  const auto est = control::kalman_gain(g.A, g.C, g.B, rho * control::Matrix::Identity(3, 3),
                                        control::Matrix::Identity(3, 3));
  out.L = est.L;
  out.filter = est.riccati;
  // x_hat' = (A_in - B_in K_x - L C_in) x_hat - B_in K_i x_i + L y;  x_i' = y - r.
  control::Matrix a = control::Matrix::Zero(11, 11);
  a.topLeftCorner(8, 8) = g.A - g.B * design.K_x - out.L * g.C;
  a.topRightCorner(8, 3) = -g.B * design.K_i;
  control::Matrix b = control::Matrix::Zero(11, 6);  // inputs [r; y]
  b.block(0, 3, 8, 3) = out.L;
  b.block(8, 0, 3, 3) = -control::Matrix::Identity(3, 3);
  b.block(8, 3, 3, 3) = control::Matrix::Identity(3, 3);
  out.controller = {a, b, -design.K, control::Matrix::Zero(3, 6)};
  out.k_lqg = {a, b.rightCols(3), design.K, control::Matrix::Zero(3, 3)};
  return out;
}

control::StateSpace lqg_loop(const Design& design, const LqgController& lqg) {
  return control::series(design.plant.system(), lqg.k_lqg);
}

LoopRecovery loop_recovery(const Design& design, double rho, const control::Vector& omega) {
  const LqgController lqg = lqg_controller(design, rho);
  LoopRecovery out;
  out.rho = rho;
  out.omega = omega;
  // Loop broken at the plant input: u -> G -> y -> K_LQG -> (-u_in).
  const control::StateSpace loop = lqg_loop(design, lqg);
  out.loop = control::singular_values(loop, omega);
  out.target = control::singular_values(target_loop(design), omega);
  out.gap.resize(omega.size());
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    out.gap(k) =
        (out.loop.col(k).array().log10() - out.target.col(k).array().log10()).abs().maxCoeff();
    for (Eigen::Index i = 0; i < out.loop.rows(); ++i) {
      const double gap_db = std::abs(20.0 * std::log10(out.loop(i, k) / out.target(i, k)));
      out.gap_db = std::max(out.gap_db, gap_db);
      if (omega(k) <= 1.0) out.gap_low_db = std::max(out.gap_low_db, gap_db);
    }
  }
  // Closed inner loop u = -K_LQG G u: stable when A_L - B_L C_L is Hurwitz.
  out.closed_loop_stable = control::is_hurwitz(loop.A - loop.B * loop.C);
  return out;
}

LqgController lqg_controller(const Model& /*model*/, const Design& design, double rho) {
  return lqg_controller(design, rho);
}

LoopRecovery loop_recovery(const Model& /*model*/, const Design& design, double rho,
                           const control::Vector& omega) {
  return loop_recovery(design, rho, omega);
}

}  // namespace optbench::heli
