#pragma once
// Bounded Levenberg–Marquardt least squares with parameter standard errors.
// Algorithm: Moré, "The Levenberg–Marquardt algorithm: implementation and
// theory", Numerical Analysis (LNM 630), 1978 — damping scaled by
// D = diag of the running maximum of J's column norms (his eq. 6.3), so the
// step is invariant to the parameters' units. The damping update follows the
// gain-ratio rule of Nielsen, "Damping parameter in Marquardt's method",
// IMM-REP-1999-05 (DTU), instead of Moré's trust-region radius: simpler, and
// equally robust on small dense problems. Steps are projected onto the box.
// The Jacobian is by central differences.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "../../core/types.hpp"

namespace optbench::sysid {

struct LeastSquares {
  // residuals(x, out): out has residual_count entries.
  std::function<void(const VectorRef&, Eigen::Ref<Eigen::VectorXd>)> residuals;
  Eigen::Index residual_count = 0;
  Bounds bounds;
};

struct LmOptions {
  int max_iterations = 100;
  double relative_cost_tolerance = 1e-12;  // stop when a step improves less than this
  double step_tolerance = 1e-10;           // relative to |x| + scale
  double initial_damping = 1e-3;
  // Checked before each iteration: true ends the fit with stop reason
  // "stopped" (a signal from outside; the result is then not converged).
  std::function<bool()> stop;
};

struct LmResult {
  Vector x;
  double cost = 0.0;  // sum of squared residuals at x
  double initial_cost = 0.0;
  int iterations = 0;
  long residual_evaluations = 0;
  std::string stop_reason;
  // sigma^2 = cost / (m - n); covariance = sigma^2 (J'J)^-1 at x. A
  // parameter whose J'J is (numerically) singular gets an infinite error.
  double sigma2 = 0.0;
  Eigen::MatrixXd covariance;
  Vector standard_errors;
  bool at_bound = false;  // some parameter ended on its bound: errors are then optimistic
};

LmResult levenberg_marquardt(const LeastSquares& problem, const VectorRef& start,
                             const LmOptions& options = {});

}  // namespace optbench::sysid
