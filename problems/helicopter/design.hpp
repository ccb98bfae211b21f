#pragma once
// The two-loop hover controller of Ma, Wu & Ding 2017 (sections 2-3) exactly
// as problems/helicopter/DEFINITION.md defines it: inner attitude
// LQI (the target feedback loop), outer position LQI, conversion unit G_a,
// the 20-state closed loop, the three 1 m step experiments and the fitness F;
// plus the Kalman filter and loop transfer recovery of DEFINITION.md section 6.
//
// Names (the paper reuses letters): K_x, K_i inner gains; F_gain outer gain;
// f the fitness; P_inner / P_outer Riccati solutions; P_ref position reference.
#include <array>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "../../control/control.hpp"
#include "../../core/types.hpp"
#include "model.hpp"

namespace optbench::heli {

// Closed-loop state layout (DEFINITION.md section 5): plant x (11), NED position (3),
// inner integrators [phi theta psi] (3), outer integrators [N E D] (3).
inline constexpr int closed_loop_states = 20;
inline constexpr int position_offset = 11;
inline constexpr int inner_integrator_offset = 14;
inline constexpr int outer_integrator_offset = 17;

// The eight weights n1..n8 (DEFINITION.md sections 2-3): n1..n3 inner integrators of
// phi, theta, psi; n4 inner input weight; n5..n7 outer integrators N, E, D;
// n8 outer input weight.
struct Weights {
  std::array<double, 8> n{};
  // n_i = 10^{z_i} (DEFINITION.md section 5); z must have 8 entries.
  static Weights from_exponents(const VectorRef& z);
  static Weights from_exponents(const std::array<double, 8>& z);
  static Weights from_values(const VectorRef& n);
};

// Inner-loop design model (DEFINITION.md section 2): x_in = [theta phi q p
// a_s b_s r psi] (plant states 3..10), u_in = [lat lon ped], y_in = [phi
// theta psi].
inline constexpr int inner_states = 8;
inline constexpr std::array<int, inner_states> inner_state_index = {
    State::theta, State::phi, State::q, State::p, State::a_s, State::b_s, State::r, State::psi};
inline constexpr std::array<int, 3> inner_input_index = {Input::lat, Input::lon, Input::ped};

struct InnerPlant {
  control::Matrix A;      // 8 x 8
  control::Matrix B;      // 8 x 3
  control::Matrix C;      // 3 x 8
  control::Matrix b_col;  // 8 x 1: the collective column restricted to x_in (only N_col in r-dot)
  // G(s) = C (sI - A)^-1 B, inputs [lat lon ped], outputs [phi theta psi].
  [[nodiscard]] control::StateSpace system() const;
};
InnerPlant inner_design_plant(const Model& model);

// The LQG/LTR inner controller (DEFINITION.md section 6): Kalman filter with
// noise at the plant input (G = B_in), Q_f = rho I, R_f = I, and the inner
// LQI gains.
struct LqgController {
  double rho = 0.0;              // 0: none designed (matrices empty)
  control::Matrix L;             // Kalman gain (8x3)
  control::CareSolution filter;  // filter Riccati solution P_f and its residual
  // Eq. 12 with x_i' = y - r: states [x_hat; x_i], inputs [r; y], output u_in.
  control::StateSpace controller;
  // With r = 0, u_in = -K_LQG(s) y; this is K_LQG (inputs y, output -u_in):
  // x_hat' = (A - B K_x - L C) x_hat - B K_i x_i + L y, x_i' = y, output
  // K_x x_hat + K_i x_i.
  control::StateSpace k_lqg;
};

enum class DesignStatus {
  ok,
  inner_riccati_failed,  // no stabilising solution for the attitude LQI
  outer_riccati_failed,  // no stabilising solution for the position LQI
  conversion_singular    // G_a singular (condition number above 1e12) or not finite
};
std::string to_string(DesignStatus status);

struct Design {
  DesignStatus status = DesignStatus::ok;
  std::string failure;  // why, when status != ok

  // Inner attitude LQI on [x_in; x_i], x_in = [theta phi q p a_s b_s r psi].
  control::Matrix A_bar, B_bar;  // 11x11, 11x3
  control::Matrix K, K_x, K_i;   // 3x11 = [K_x (3x8) K_i (3x3)]
  control::Matrix P_inner;       // 11x11
  double inner_residual = 0.0;   // relative Riccati residual
  double inner_max_real = 0.0;   // max Re eig(A_bar - B_bar K)
  // Outer position LQI on [p v x_p].
  control::Matrix F_gain;   // 3x9
  control::Matrix P_outer;  // 9x9
  double outer_residual = 0.0;
  double outer_max_real = 0.0;
  // Conversion unit: u_tilde = [col phi_r theta_r] = G_a^-1 u_out.
  control::Matrix G_a;         // 3x3
  double G_a_condition = 0.0;  // 2-norm condition number
  // 20-state closed loop, input P_ref (3); outputs: position (rows of the
  // state) and the plant inputs delta = C_input x (no feedthrough).
  control::Matrix A_closed, B_closed;  // 20x20, 20x3
  control::Matrix C_input;             // 4x20
  Eigen::VectorXcd closed_loop_eigenvalues;
  double max_real_eig = 0.0;
  bool stable = false;  // max_real_eig < -1e-6 (DEFINITION.md section 5, check 2)

  Weights weights;   // what it was designed with
  InnerPlant plant;  // the inner design model the gains were computed on
  // The observer-based inner controller when one was designed (design_lqg
  // with rho > 0); otherwise lqg.rho = 0 and its matrices are empty.
  LqgController lqg;
};

// The whole design chain. Never throws for numerical trouble: `status` says
// which step failed (the matrices computed before it are filled in).
Design design_controller(const Model& model, const Weights& weights);

// The controller that is flown and analysed (flight test, margins, Monte
// Carlo): design_controller, then for rho > 0 the LQG/LTR inner controller in
// `lqg`. Throws NumericalError when the design chain fails (status not ok)
// and control::RiccatiError when the filter Riccati equation does.
Design design_lqg(const Model& model, const Weights& weights, double rho);

struct FitnessOptions {
  double l1 = 1.0;  // weight of the ITAE term
  double l2 = 1.0;  // weight of the control-effort term
};

// Fitness penalties (DEFINITION.md section 5, checks 1 and 2).
inline constexpr double design_failure_penalty = 1e7;
inline constexpr double instability_penalty = 1e6;
inline constexpr double stability_margin = 1e-6;

struct Fitness {
  enum class Outcome { ok, design_failed, unstable };
  Outcome outcome = Outcome::ok;
  double f = 0.0;       // what the optimisers minimise; always finite
  double itae = 0.0;    // sum over experiments and samples of dt t_k ||P_ref - p||_1
  double effort = 0.0;  // sum over experiments and samples of dt delta'delta
  bool stable = false;
  // Largest real part of the 20-state loop's eigenvalues, when computed: for
  // every unstable loop, and for stable ones with FitnessDetail::with_eigenvalues
  // or when the fast stability proof did not apply. 0 otherwise.
  double max_real_eig = 0.0;
  bool max_real_eig_computed = false;
};

// What evaluate() computes beyond F: fitness_only is the optimisation hot
// path; with_eigenvalues always reports max_real_eig (diagnostics, CLI).
enum class FitnessDetail { fitness_only, with_eigenvalues };

// Fast evaluator (the optimisation hot path): model-dependent matrices are
// prepared once; evaluate() is const, thread-safe and allocation-free.
class FitnessEvaluator {
 public:
  explicit FitnessEvaluator(const Model& model, FitnessOptions options = {});
  ~FitnessEvaluator();
  FitnessEvaluator(FitnessEvaluator&&) noexcept;
  FitnessEvaluator& operator=(FitnessEvaluator&&) noexcept;
  [[nodiscard]] Fitness evaluate(const Weights& weights,
                                 FitnessDetail detail = FitnessDetail::fitness_only) const;
  [[nodiscard]] const Model& model() const;
  [[nodiscard]] const FitnessOptions& options() const;

 private:
  struct Prepared;
  std::unique_ptr<Prepared> prepared_;
};

Fitness evaluate_fitness(const Model& model, const Weights& weights,
                         const FitnessOptions& options = {},
                         FitnessDetail detail = FitnessDetail::with_eigenvalues);

// Reference simulation (sample-by-sample propagation of the exact ZOH model),
// for figures and for checking the fast path: one unit step of P_ref along
// `axis` (0 N, 1 E, 2 D). Columns are t_k = k dt, k = 0..samples.
struct StepResponse {
  control::Vector time;    // samples + 1
  control::Matrix states;  // 20 x (samples + 1)
  control::Matrix inputs;  // 4 x (samples + 1): [col lat lon ped]
};
StepResponse simulate_step(const Design& design, int axis, double duration = 20.0,
                           double dt = 0.01);
// F by the reference simulation (slow; requires a stable design).
Fitness fitness_by_simulation(const Design& design, const FitnessOptions& options = {});

// ---- DEFINITION.md section 6: Kalman filter and loop transfer recovery ----

// G(s) of the inner design model: inner_design_plant(model).system().
control::StateSpace inner_plant(const Model& model);
// Target loop G_g(s) = K (sI - A_bar)^-1 B_bar (full-state LQI, loop broken
// at the plant input).
control::StateSpace target_loop(const Design& design);

// The LQG/LTR inner controller for `rho` on the design's own inner plant.
// Throws control::RiccatiError if the filter Riccati equation fails,
// ConfigError unless rho is positive and finite.
LqgController lqg_controller(const Design& design, double rho);
// The loop broken at the plant input, K_LQG(s) G(s), G the design's inner plant.
control::StateSpace lqg_loop(const Design& design, const LqgController& lqg);

// Loop transfer recovery at one rho on the frequency grid `omega`.
struct LoopRecovery {
  double rho = 0.0;
  control::Vector omega;
  control::Matrix loop;    // singular values of K_LQG(jw) G(jw), one column per w (descending)
  control::Matrix target;  // singular values of G_g(jw)
  // Per frequency: max over i of |log10 sigma_i(loop) - log10 sigma_i(target)|.
  control::Vector gap;
  // max over w and i of |20 log10(sigma_i(loop) / sigma_i(target))| (dB),
  // over the whole grid and over w <= 1 rad/s.
  double gap_db = 0.0;
  double gap_low_db = 0.0;
  // The LQG inner loop u = -K_LQG G u on the design plant is stable.
  bool closed_loop_stable = false;
};
LoopRecovery loop_recovery(const Design& design, double rho, const control::Vector& omega);

// The same two with the model passed as well, for existing callers: the
// design's own inner plant is used (it is the model's, as design_controller
// made it).
LqgController lqg_controller(const Model& model, const Design& design, double rho);
LoopRecovery loop_recovery(const Model& model, const Design& design, double rho,
                           const control::Vector& omega);

}  // namespace optbench::heli
