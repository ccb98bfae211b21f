#include "control.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "kernels.hpp"
#include "margins.hpp"

namespace optbench::control {

namespace {
constexpr int Dyn = Eigen::Dynamic;

RiccatiFailure failure_of(kernels::CareStatus status) {
  switch (status) {
    case kernels::CareStatus::weight_not_positive_definite:
      return RiccatiFailure::weight_not_positive_definite;
    case kernels::CareStatus::singular_iterate: return RiccatiFailure::singular_iterate;
    case kernels::CareStatus::not_converged: return RiccatiFailure::not_converged;
    case kernels::CareStatus::ill_conditioned_subspace:
      return RiccatiFailure::ill_conditioned_subspace;
    case kernels::CareStatus::non_finite: return RiccatiFailure::non_finite;
    case kernels::CareStatus::not_stabilising:
    case kernels::CareStatus::ok: break;
  }
  return RiccatiFailure::not_stabilising;
}

void require_shapes(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r) {
  const auto n = a.rows();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != b.cols() ||
      r.cols() != b.cols())
    throw ConfigError("Riccati equation: inconsistent shapes A " + std::to_string(a.rows()) + "x" +
                      std::to_string(a.cols()) + ", B " + std::to_string(b.rows()) + "x" +
                      std::to_string(b.cols()) + ", Q " + std::to_string(q.rows()) + "x" +
                      std::to_string(q.cols()) + ", R " + std::to_string(r.rows()) + "x" +
                      std::to_string(r.cols()));
}

// Y (p x q, p, q <= 2) with S' Y + Y T = C, for the diagonal blocks S, T of
// a real Schur form: the Kronecker system (I_q (x) S' + T' (x) I_p) vec Y =
// vec C of order pq <= 4 by Gaussian elimination with partial pivoting. Its
// eigenvalues are the sums lambda_i(S) + lambda_j(T); a pivot at most
// 1e-14 * scale (scale = max |T| of the whole Schur form) means such a sum
// is zero to rounding, and the Lyapunov equation is singular.
Matrix solve_small_sylvester(const Matrix& s, const Matrix& t, const Matrix& c, double scale) {
  const Eigen::Index p = s.rows(), q = t.rows(), order = p * q;
  double k[4][5] = {};  // the system, its right-hand side in column `order`
  for (Eigen::Index j = 0; j < q; ++j)
    for (Eigen::Index i = 0; i < p; ++i) {
      const Eigen::Index r = i + p * j;
      for (Eigen::Index l = 0; l < q; ++l)
        for (Eigen::Index m = 0; m < p; ++m) {
          double entry = 0.0;
          if (l == j) entry += s(m, i);  // (S' Y)(i, j) = sum_m S(m, i) Y(m, j)
          if (m == i) entry += t(l, j);  // (Y T)(i, j) = sum_l Y(i, l) T(l, j)
          k[r][m + p * l] = entry;
        }
      k[r][order] = c(i, j);
    }
  for (Eigen::Index col = 0; col < order; ++col) {
    Eigen::Index pivot = col;
    for (Eigen::Index r = col + 1; r < order; ++r)
      if (std::abs(k[r][col]) > std::abs(k[pivot][col])) pivot = r;
    if (!(std::abs(k[pivot][col]) > 1e-14 * scale))
      throw NumericalError("Lyapunov equation is singular: eigenvalues of A and -A' coincide");
    if (pivot != col) std::swap(k[pivot], k[col]);
    for (Eigen::Index r = col + 1; r < order; ++r) {
      const double factor = k[r][col] / k[col][col];
      for (Eigen::Index e = col; e <= order; ++e) k[r][e] -= factor * k[col][e];
    }
  }
  Matrix y(p, q);
  for (Eigen::Index r = order - 1; r >= 0; --r) {
    double sum = k[r][order];
    for (Eigen::Index e = r + 1; e < order; ++e) sum -= k[r][e] * y(e % p, e / p);
    y(r % p, r / p) = sum / k[r][r];
  }
  return y;
}
}  // namespace

std::string to_string(RiccatiFailure failure) {
  switch (failure) {
    case RiccatiFailure::weight_not_positive_definite: return "weight not positive definite";
    case RiccatiFailure::singular_iterate:
      return "singular sign-function iterate (Hamiltonian eigenvalue on the imaginary axis)";
    case RiccatiFailure::not_converged:
      return "sign iteration did not converge (Hamiltonian eigenvalues near the imaginary axis)";
    case RiccatiFailure::ill_conditioned_subspace:
      return "stable invariant subspace is not a graph [I; P] (no stabilising solution)";
    case RiccatiFailure::non_finite: return "non-finite values (overflow)";
    case RiccatiFailure::not_stabilising: return "solution is not stabilising";
    case RiccatiFailure::inaccurate: return "residual too large after refinement";
  }
  return "unknown";
}

namespace kernels {
bool newton_kleinman_step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& g,
                          const Eigen::MatrixXd& q, Eigen::MatrixXd& p) {
  const Matrix closed = a - g * p;
  const Matrix w = q + p * g * p;
  try {
    p = solve_lyapunov(closed, w);
  } catch (const NumericalError&) {
    return false;
  }
  return p.allFinite();
}
}  // namespace kernels

double care_relative_residual(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r,
                              const Matrix& p) {
  require_shapes(a, b, q, r);
  const Matrix g = b * r.llt().solve(b.transpose());
  return kernels::care_relative_residual<Dyn>(a, g, q, p);
}

CareSolution solve_care(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r) {
  require_shapes(a, b, q, r);
  CareSolution out;
  Matrix g;
  const auto status =
      kernels::care_sign_function<Dyn, Dyn>(a, b, q, r, out.P, g, out.sign_iterations);
  if (status != kernels::CareStatus::ok)
    throw RiccatiError(failure_of(status), "Riccati equation: " + to_string(failure_of(status)));
  out.relative_residual = kernels::care_relative_residual<Dyn>(a, g, q, out.P);
  // Newton-Kleinman converges quadratically from a stabilising start, so one
  // or two steps bring a sign-function solution spoilt by rounding in an
  // ill-conditioned Hamiltonian back to the rounding level of the equation.
  while (out.relative_residual > care_refine_above && out.refinement_steps < 3) {
    Matrix candidate = out.P;
    if (!kernels::newton_kleinman_step(a, g, q, candidate)) break;
    const double residual = kernels::care_relative_residual<Dyn>(a, g, q, candidate);
    ++out.refinement_steps;
    if (!(residual < out.relative_residual)) break;
    out.P = 0.5 * (candidate + candidate.transpose());
    out.relative_residual = residual;
  }
  out.closed_loop_max_real = kernels::max_real_eigenvalue<Dyn>(Matrix(a - g * out.P));
  if (!(out.closed_loop_max_real < 0.0))
    throw RiccatiError(RiccatiFailure::not_stabilising,
                       "Riccati equation: solution is not stabilising (max Re eig(A - G P) = " +
                           std::to_string(out.closed_loop_max_real) + ")");
  if (!(out.relative_residual <= care_accept_below))
    throw RiccatiError(RiccatiFailure::inaccurate, "Riccati equation: relative residual " +
                                                       std::to_string(out.relative_residual) +
                                                       " after refinement");
  return out;
}

Matrix solve_lyapunov(const Matrix& a, const Matrix& w) {
  // A = U T U' (real Schur form: T quasi-upper triangular, 1x1 blocks for
  // real eigenvalues and 2x2 blocks for complex pairs). With Y = U' X U and
  // V = U' W U the equation becomes T'Y + YT + V = 0. T' is block lower
  // triangular, so block (I, J) of Y solves the small Sylvester equation
  //   T_II' Y_IJ + Y_IJ T_JJ = -V_IJ - sum_{K<I} T_KI' Y_KJ - sum_{K<J} Y_IK T_KJ
  // once the blocks above it and to its left are known (Bartels & Stewart
  // 1972, Comm. ACM 15:820-826, on the real Schur form; Golub & Van Loan,
  // "Matrix Computations", 4th ed. 2013, section 7.6.3). Real arithmetic
  // throughout: the Schur form is the one the eigenvalue solver computes.
  const Eigen::Index n = a.rows();
  if (a.cols() != n || w.rows() != n || w.cols() != n)
    throw ConfigError("Lyapunov equation: A and W must be square of the same size");
  const Eigen::RealSchur<Matrix> schur(a);
  if (schur.info() != Eigen::Success) throw NumericalError("Lyapunov equation: Schur form failed");
  const Matrix& t = schur.matrixT();
  const Matrix& u = schur.matrixU();
  const Matrix v = u.transpose() * w * u;
  // First row of every diagonal block (RealSchur leaves exact zeros below
  // the diagonal outside the 2x2 blocks), then n.
  std::vector<Eigen::Index> block_start;
  for (Eigen::Index i = 0; i < n; i += (i + 1 < n && t(i + 1, i) != 0.0) ? 2 : 1)
    block_start.push_back(i);
  block_start.push_back(n);
  const double scale = t.cwiseAbs().maxCoeff();
  const std::size_t blocks = block_start.size() - 1;
  Matrix y = Matrix::Zero(n, n);
  for (std::size_t jb = 0; jb < blocks; ++jb) {
    const Eigen::Index col = block_start[jb], q = block_start[jb + 1] - col;
    Matrix rhs = -v.middleCols(col, q);
    if (col > 0) rhs.noalias() -= y.leftCols(col) * t.block(0, col, col, q);
    for (std::size_t ib = 0; ib < blocks; ++ib) {
      const Eigen::Index row = block_start[ib], p = block_start[ib + 1] - row;
      Matrix c = rhs.middleRows(row, p);
      if (row > 0) c.noalias() -= t.block(0, row, row, p).transpose() * y.block(0, col, row, q);
      y.block(row, col, p, q) =
          solve_small_sylvester(t.block(row, row, p, p), t.block(col, col, q, q), c, scale);
    }
  }
  Matrix x = u * y * u.transpose();
  return 0.5 * (x + x.transpose());
}

Regulator lqr(const Matrix& a, const Matrix& b, const Matrix& q, const Matrix& r) {
  Regulator out;
  out.riccati = solve_care(a, b, q, r);
  out.K = r.llt().solve(b.transpose() * out.riccati.P);
  return out;
}

Augmented lqi_augment(const Matrix& a, const Matrix& b, const Matrix& c) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  const Eigen::Index p = c.rows();
  if (a.cols() != n || b.rows() != n || c.cols() != n)
    throw ConfigError("LQI augmentation: inconsistent shapes of A, B, C");
  Augmented out{Matrix::Zero(n + p, n + p), Matrix::Zero(n + p, m)};
  out.A.topLeftCorner(n, n) = a;
  out.A.bottomLeftCorner(p, n) = c;
  out.B.topRows(n) = b;
  return out;
}

Regulator lqi(const Matrix& a, const Matrix& b, const Matrix& c, const Matrix& q_augmented,
              const Matrix& r) {
  const Augmented aug = lqi_augment(a, b, c);
  return lqr(aug.A, aug.B, q_augmented, r);
}

Estimator kalman_gain(const Matrix& a, const Matrix& c, const Matrix& g, const Matrix& q_noise,
                      const Matrix& r_noise) {
  // Duality: the filter Riccati equation is the regulator one for (A', C').
  Estimator out;
  const Matrix process = g * q_noise * g.transpose();
  out.riccati =
      solve_care(a.transpose(), c.transpose(), 0.5 * (process + process.transpose()), r_noise);
  out.L = r_noise.llt().solve(c * out.riccati.P).transpose();
  return out;
}

Matrix expm(const Matrix& a) {
  if (a.rows() != a.cols()) throw ConfigError("expm: matrix must be square");
  return kernels::expm<Dyn>(a);
}

DiscreteSystem c2d_zoh(const Matrix& a, const Matrix& b, double dt) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  if (a.cols() != n || b.rows() != n) throw ConfigError("c2d_zoh: inconsistent shapes of A, B");
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw ConfigError("c2d_zoh: dt = " + std::to_string(dt) + " must be positive");
  // NaN or inf in A or B would come out as NaN matrices (expm propagates
  // them): a typed error naming the first such entry instead, so the caller
  // learns which input was bad.
  const auto first_non_finite = [](const Matrix& x, const char* name) -> std::string {
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      for (Eigen::Index i = 0; i < x.rows(); ++i)
        if (!std::isfinite(x(i, j)))
          return std::string(name) + "(" + std::to_string(i) + "," + std::to_string(j) +
                 ") = " + std::to_string(x(i, j));
    return {};
  };
  for (const auto& bad : {first_non_finite(a, "A"), first_non_finite(b, "B")})
    if (!bad.empty()) throw NumericalError("c2d_zoh: " + bad + " is not finite; cannot discretise");
  Matrix block = Matrix::Zero(n + m, n + m);
  block.topLeftCorner(n, n) = a * dt;
  block.topRightCorner(n, m) = b * dt;
  const Matrix e = kernels::expm<Dyn>(block);
  // Finite input can still overflow (e.g. A dt with an eigenvalue above ~709).
  if (!e.allFinite())
    throw NumericalError("c2d_zoh: exp([A B; 0 0] dt) overflowed (dt = " + std::to_string(dt) +
                         ", max |A| dt = " + std::to_string(a.cwiseAbs().maxCoeff() * dt) +
                         "): Phi/Gamma are not finite");
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

Eigen::VectorXcd eigenvalues(const Matrix& a) {
  Eigen::EigenSolver<Matrix> solver(a, false);
  if (solver.info() != Eigen::Success) throw NumericalError("eigenvalues: QR iteration failed");
  return solver.eigenvalues();
}

double max_real_eigenvalue(const Matrix& a) { return eigenvalues(a).real().maxCoeff(); }

bool is_hurwitz(const Matrix& a, double margin) { return max_real_eigenvalue(a) < -margin; }

Eigen::MatrixXcd frequency_response(const StateSpace& s, double omega) {
  Eigen::MatrixXcd g = FrequencyResponse(s.A, s.B, s.C)(omega);
  if (s.D.size() != 0) g.real() += s.D;
  return g;
}

Matrix singular_values(const StateSpace& s, const Vector& omegas) {
  // One Hessenberg reduction for all frequencies (margins.hpp). The singular
  // values of G = G_re + j G_im are those of the real matrix
  // [G_re -G_im; G_im G_re], each twice (it is G acting on [Re x; Im x]):
  // every second one of its descending list.
  const FrequencyResponse response(s.A, s.B, s.C);
  const Eigen::Index count = std::min(s.C.rows(), s.B.cols());
  Matrix out(count, omegas.size());
  for (Eigen::Index k = 0; k < omegas.size(); ++k) {
    Eigen::MatrixXcd g = response(omegas(k));
    if (s.D.size() != 0) g.real() += s.D;
    const Eigen::Index rows = g.rows(), cols = g.cols();
    Matrix real_form(2 * rows, 2 * cols);
    real_form << g.real(), -g.imag(), g.imag(), g.real();
    const Eigen::JacobiSVD<Matrix> svd(real_form);
    for (Eigen::Index i = 0; i < count; ++i) out(i, k) = svd.singularValues()(2 * i);
  }
  return out;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  const Eigen::Index n1 = first.A.rows();
  const Eigen::Index n2 = second.A.rows();
  const Matrix d1 = first.D.size() ? first.D : Matrix::Zero(first.C.rows(), first.B.cols());
  const Matrix d2 = second.D.size() ? second.D : Matrix::Zero(second.C.rows(), second.B.cols());
  StateSpace out;
  out.A = Matrix::Zero(n1 + n2, n1 + n2);
  out.A.topLeftCorner(n1, n1) = first.A;
  out.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  out.A.bottomRightCorner(n2, n2) = second.A;
  out.B.resize(n1 + n2, first.B.cols());
  out.B.topRows(n1) = first.B;
  out.B.bottomRows(n2) = second.B * d1;
  out.C.resize(second.C.rows(), n1 + n2);
  out.C.leftCols(n1) = d2 * first.C;
  out.C.rightCols(n2) = second.C;
  out.D = d2 * d1;
  return out;
}

Vector logspace(double lo, double hi, int n) {
  if (n < 2) return Vector::Constant(1, std::pow(10.0, lo));
  Vector out(n);
  for (int i = 0; i < n; ++i) out(i) = std::pow(10.0, lo + (hi - lo) * i / (n - 1));
  return out;
}

}  // namespace optbench::control
