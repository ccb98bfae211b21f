#include "levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "../../core/errors.hpp"

namespace optbench::sysid {

namespace {

struct Evaluation {
  const LeastSquares& problem;
  long count = 0;
  double cost(const Vector& x, Eigen::VectorXd& r) {
    problem.residuals(x, r);
    ++count;
    const double c = r.squaredNorm();
    return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
  }
};

Vector project(const Vector& x, const Bounds& b) { return x.cwiseMax(b.lower).cwiseMin(b.upper); }

// Central differences with step h_j = eps^(1/3) * max(|x_j|, 1e-3 * range_j),
// shifted inside the box near a bound (one-sided there).
Eigen::MatrixXd jacobian(Evaluation& eval, const Vector& x, const Eigen::VectorXd& r0,
                         const Bounds& b) {
  const Eigen::Index m = eval.problem.residual_count, n = x.size();
  Eigen::MatrixXd jac(m, n);
  Eigen::VectorXd plus(m), minus(m);
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  for (Eigen::Index j = 0; j < n; ++j) {
    const double range = b.upper(j) - b.lower(j);
    const double h = cbrt_eps * std::max(std::abs(x(j)), 1e-3 * range);
    Vector xp = x, xm = x;
    xp(j) = std::min(x(j) + h, b.upper(j));
    xm(j) = std::max(x(j) - h, b.lower(j));
    const double span = xp(j) - xm(j);
    if (xp(j) != x(j))
      eval.cost(xp, plus);
    else
      plus = r0;
    if (xm(j) != x(j))
      eval.cost(xm, minus);
    else
      minus = r0;
    jac.col(j) = (plus - minus) / span;
  }
  return jac;
}

}  // namespace

LmResult levenberg_marquardt(const LeastSquares& problem, const VectorRef& start,
                             const LmOptions& options) {
  const Eigen::Index n = start.size(), m = problem.residual_count;
  if (m < n)
    throw ConfigError("levenberg_marquardt: " + std::to_string(m) + " residuals for " +
                      std::to_string(n) + " parameters");
  Evaluation eval{problem};
  LmResult out;
  Vector x = project(start, problem.bounds);
  Eigen::VectorXd r(m), r_trial(m);
  double cost = eval.cost(x, r);
  out.initial_cost = cost;
  if (!std::isfinite(cost)) throw NumericalError("levenberg_marquardt: cost not finite at start");
  Eigen::MatrixXd jac = jacobian(eval, x, r, problem.bounds);
  Vector scale = jac.colwise().norm().transpose().cwiseMax(1e-12);
  double damping = options.initial_damping;
  double nu = 2.0;
  out.stop_reason = "iteration limit";
  for (out.iterations = 0; out.iterations < options.max_iterations;) {
    if (options.stop && options.stop()) {
      out.stop_reason = "stopped";
      break;
    }
    ++out.iterations;
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Vector gradient = jac.transpose() * r;
    scale = scale.cwiseMax(jac.colwise().norm().transpose());
    bool improved = false;
    // Inner loop: raise the damping until a step lowers the cost.
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::MatrixXd lhs = jtj;
      lhs.diagonal() += damping * scale.cwiseAbs2();
      const Vector step = -lhs.ldlt().solve(gradient);
      const Vector trial = project(x + step, problem.bounds);
      const Vector taken = trial - x;
      if (taken.norm() <= options.step_tolerance * (x.norm() + options.step_tolerance)) {
        out.stop_reason = "step below tolerance";
        break;
      }
      const double trial_cost = eval.cost(trial, r_trial);
      // Gain ratio: actual over predicted decrease of the linear model.
      const double predicted = -(2.0 * gradient.dot(taken) + (jac * taken).squaredNorm());
      const double actual = cost - trial_cost;
      if (std::isfinite(trial_cost) && actual > 0.0) {
        const double rho = predicted > 0.0 ? actual / predicted : 0.0;
        damping *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2.0;
        const double relative = actual / std::max(cost, 1e-300);
        x = trial;
        r = r_trial;
        cost = trial_cost;
        improved = true;
        if (relative < options.relative_cost_tolerance)
          out.stop_reason = "cost change below tolerance";
      } else {
        damping *= nu;
        nu *= 2.0;
      }
    }
    if (!improved) {
      if (out.stop_reason == "iteration limit") out.stop_reason = "no improving step";
      break;
    }
    jac = jacobian(eval, x, r, problem.bounds);
    if (out.stop_reason != "iteration limit") break;
  }
  out.x = x;
  out.cost = cost;
  out.residual_evaluations = eval.count;
  const Eigen::Index dof = std::max<Eigen::Index>(1, m - n);
  out.sigma2 = cost / static_cast<double>(dof);
  const Eigen::MatrixXd jtj = jac.transpose() * jac;
  // Invert through the eigen-decomposition so that a (numerically) singular
  // direction shows as an infinite error rather than a meaningless number.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::VectorXd inverse_values(n);
  bool singular = false;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double v = eig.eigenvalues()(i);
    if (v > largest * 1e-14 && v > 0.0)
      inverse_values(i) = 1.0 / v;
    else {
      inverse_values(i) = 0.0;
      singular = true;
    }
  }
  out.covariance = out.sigma2 * eig.eigenvectors() * inverse_values.asDiagonal() *
                   eig.eigenvectors().transpose();
  out.standard_errors = out.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  if (singular) {
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        if (inverse_values(j) == 0.0 && std::abs(eig.eigenvectors()(i, j)) > 1e-8)
          out.standard_errors(i) = std::numeric_limits<double>::infinity();
  }
  for (Eigen::Index i = 0; i < n; ++i)
    out.at_bound =
        out.at_bound || x(i) <= problem.bounds.lower(i) || x(i) >= problem.bounds.upper(i);
  return out;
}

}  // namespace optbench::sysid
