#pragma once
// Templates behind the control toolkit, written once for fixed and dynamic
// Eigen sizes: the public API (control.hpp) instantiates them with
// Eigen::Dynamic, the helicopter fitness with its compile-time sizes, so the
// hot path allocates nothing. Include only from .cpp files (heavy templates).
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace optbench::control::detail {

// Why a Riccati solve failed; `ok` when P is the stabilising solution.
enum class CareStatus {
  ok,
  weight_not_positive_definite,  // R is not symmetric positive definite
  singular_iterate,              // a sign-function iterate is singular: eigenvalue on the imaginary axis
  not_converged,                 // the sign iteration did not settle (eigenvalues near the axis)
  ill_conditioned_subspace,      // [W12; W22+I] rank deficient: no stabilising solution
  non_finite,                    // overflow somewhere
  not_stabilising                // A - G P has an eigenvalue with real part >= 0
};

inline constexpr int twice(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : 2 * n; }

template <class Derived>
double norm1(const Eigen::MatrixBase<Derived>& a) {
  return a.cwiseAbs().colwise().sum().maxCoeff();
}

// Relative residual of A'P + PA - PGP + Q (Frobenius norms), scaled by the
// sum of the norms of its terms as in the spec, section 5.
template <int N>
double care_relative_residual(const Eigen::Matrix<double, N, N>& a,
                              const Eigen::Matrix<double, N, N>& g,
                              const Eigen::Matrix<double, N, N>& q,
                              const Eigen::Matrix<double, N, N>& p) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat at_p = a.transpose() * p;
  const Mat pgp = p * g * p;
  const Mat residual = at_p + at_p.transpose() - pgp + q;
  const double scale = 2.0 * at_p.norm() + pgp.norm() + q.norm();
  if (scale == 0.0) return residual.norm();
  return residual.norm() / scale;
}

struct SignIterationSettings {
  int max_iterations = 100;
  // Converged when ||Z_{k+1} - Z_k||_1 <= tolerance * ||Z_{k+1}||_1. The
  // iteration converges quadratically, so one step past this costs nothing in
  // accuracy; 1e-13 is a few hundred ulps for the 1-norm of a 22x22 matrix.
  double tolerance = 1e-13;
  // Determinant scaling is switched off once the relative change drops below
  // this, where it no longer speeds convergence and may spoil it (Higham,
  // "Functions of Matrices", SIAM 2008, section 5.5).
  double stop_scaling_below = 1e-2;
};

// Stabilising solution of the continuous algebraic Riccati equation
//   A'P + PA - P G P + Q = 0,   G = B R^-1 B'
// by the matrix sign function of the Hamiltonian H = [A -G; -Q -A'] with
// Newton's iteration Z <- (c Z + (c Z)^-1)/2 and determinant scaling
// c = |det Z|^(-1/2n) (Roberts 1971/1980, Int. J. Control 32:677-687;
// Byers 1987, Linear Algebra Appl. 85:267-279; Kenney & Laub 1995, IEEE TAC
// 40:1330-1348). P is read from the stable invariant subspace, ker(W + I) =
// range [I; P], as the least-squares solution of [W12; W22+I] P = -[W11+I; W21]
// (Gardiner & Laub 1986, Int. J. Control 44:823-832). `g_out` receives G.
template <int N, int M>
CareStatus care_sign_function(const Eigen::Matrix<double, N, N>& a,
                              const Eigen::Matrix<double, N, M>& b,
                              const Eigen::Matrix<double, N, N>& q,
                              const Eigen::Matrix<double, M, M>& r,
                              Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, N, N>& g_out,
                              int& iterations, const SignIterationSettings& settings = {}) {
  constexpr int H = twice(N);
  using Mat = Eigen::Matrix<double, N, N>;
  using HMat = Eigen::Matrix<double, H, H>;
  const Eigen::Index n = a.rows();
  iterations = 0;

  Eigen::LLT<Eigen::Matrix<double, M, M>> r_factor(r);
  if (r_factor.info() != Eigen::Success) return CareStatus::weight_not_positive_definite;
  const Eigen::Matrix<double, M, N> r_inv_bt = r_factor.solve(b.transpose());
  g_out.noalias() = b * r_inv_bt;
  g_out = 0.5 * (g_out + g_out.transpose()).eval();

  HMat z(2 * n, 2 * n);
  z.topLeftCorner(n, n) = a;
  z.topRightCorner(n, n) = -g_out;
  z.bottomLeftCorner(n, n) = -q;
  z.bottomRightCorner(n, n) = -a.transpose();

  bool scaling = true;
  bool converged = false;
  bool final_step = false;
  HMat next(2 * n, 2 * n);
  Eigen::PartialPivLU<HMat> lu(2 * n);
  for (int k = 0; k < settings.max_iterations; ++k) {
    iterations = k + 1;
    lu.compute(z);
    // log|det Z| from the LU diagonal: the determinant itself over/underflows.
    double log_abs_det = 0.0;
    const auto& packed = lu.matrixLU();
    for (Eigen::Index i = 0; i < 2 * n; ++i) {
      const double d = std::abs(packed(i, i));
      if (!(d > 0.0) || !std::isfinite(d)) return CareStatus::singular_iterate;
      log_abs_det += std::log(d);
    }
    const double c = scaling ? std::exp(-log_abs_det / static_cast<double>(2 * n)) : 1.0;
    next.noalias() = lu.inverse();
    next *= 0.5 / c;
    next.noalias() += (0.5 * c) * z;
    if (!next.allFinite()) return CareStatus::non_finite;
    const double change = norm1(next - z) / norm1(next);
    z.swap(next);
    if (change <= settings.tolerance || final_step) {
      converged = true;
      break;
    }
    // Quadratic convergence: once the change is below sqrt(tolerance) the
    // next iterate is accurate to rounding, and a further change test could
    // stagnate at cond(H)*eps above the tolerance, so take one last step.
    if (change * change <= settings.tolerance) final_step = true;
    if (change < settings.stop_scaling_below) scaling = false;
  }
  if (!converged) return CareStatus::not_converged;

  using Stack = Eigen::Matrix<double, H, N>;
  Stack lhs(2 * n, n);
  Stack rhs(2 * n, n);
  lhs.topRows(n) = z.topRightCorner(n, n);
  lhs.bottomRows(n) = z.bottomRightCorner(n, n) + Mat::Identity(n, n);
  rhs.topRows(n) = -(z.topLeftCorner(n, n) + Mat::Identity(n, n));
  rhs.bottomRows(n) = -z.bottomLeftCorner(n, n);
  Eigen::ColPivHouseholderQR<Stack> qr(lhs);
  // Rank below n: the stable subspace is not a graph [I; P] (no stabilising
  // solution, e.g. an unstabilisable mode).
  qr.setThreshold(1e-10);
  if (qr.rank() < n) return CareStatus::ill_conditioned_subspace;
  p = qr.solve(rhs);
  p = 0.5 * (p + p.transpose()).eval();
  if (!p.allFinite()) return CareStatus::non_finite;
  return CareStatus::ok;
}

// Largest real part of the eigenvalues of a real square matrix (eigenvalues
// only: real Schur form via Hessenberg QR, no eigenvectors).
template <int N>
double max_real_eigenvalue(const Eigen::Matrix<double, N, N>& a) {
  Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(a, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return solver.eigenvalues().real().maxCoeff();
}

// Matrix exponential by scaling and squaring with diagonal Pade approximants
// of degree 3, 5, 7, 9 or 13 chosen from the 1-norm (Higham 2005, "The
// scaling and squaring method for the matrix exponential revisited", SIAM J.
// Matrix Anal. Appl. 26:1179-1193, Algorithm 2.3; theta_m and b_j from its
// Table 2.3 and eq. 2.8 -- backward error below unit roundoff).
template <int N>
Eigen::Matrix<double, N, N> expm(const Eigen::Matrix<double, N, N>& a) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Eigen::Index n = a.rows();
  const Mat ident = Mat::Identity(n, n);
  const double norm = norm1(a);
  if (!std::isfinite(norm)) return Mat::Constant(n, n, std::numeric_limits<double>::quiet_NaN());

  auto pade_low = [&](const double* bc, int degree, const Mat& x) {
    // U = x * sum b_{2j+1} x^{2j}, V = sum b_{2j} x^{2j}
    const Mat x2 = x * x;
    Mat even_power = ident;
    Mat u_inner = bc[1] * ident;
    Mat v = bc[0] * ident;
    for (int j = 2; j <= degree; j += 2) {
      even_power = (even_power * x2).eval();
      v += bc[j] * even_power;
      u_inner += bc[j + 1] * even_power;
    }
    const Mat u = x * u_inner;
    return Mat(Eigen::PartialPivLU<Mat>(v - u).solve(v + u));
  };

  static constexpr double b3[] = {120.0, 60.0, 12.0, 1.0};
  static constexpr double b5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
  static constexpr double b7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                                  25200.0,    1512.0,    56.0,      1.0};
  static constexpr double b9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0,
                                  30270240.0,    2162160.0,    110880.0,     3960.0,
                                  90.0,          1.0};
  static constexpr double b13[] = {64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
                                   1187353796428800.0,  129060195264000.0,   10559470521600.0,
                                   670442572800.0,      33522128640.0,       1323241920.0,
                                   40840800.0,          960960.0,            16380.0,
                                   182.0,               1.0};
  if (norm <= 1.495585217958292e-2) return pade_low(b3, 3, a);
  if (norm <= 2.539398330063230e-1) return pade_low(b5, 5, a);
  if (norm <= 9.504178996162932e-1) return pade_low(b7, 7, a);
  if (norm <= 2.097847961257068e0) return pade_low(b9, 9, a);

  constexpr double theta13 = 5.371920351148152e0;
  int squarings = 0;
  if (norm > theta13) squarings = static_cast<int>(std::ceil(std::log2(norm / theta13)));
  const Mat x = a * std::ldexp(1.0, -squarings);
  const Mat x2 = x * x;
  const Mat x4 = x2 * x2;
  const Mat x6 = x4 * x2;
  const Mat u_high = b13[13] * x6 + b13[11] * x4 + b13[9] * x2;
  const Mat u_low = b13[7] * x6 + b13[5] * x4 + b13[3] * x2 + b13[1] * ident;
  Mat u_inner = x6 * u_high;
  u_inner += u_low;
  const Mat u = x * u_inner;
  const Mat v_high = b13[12] * x6 + b13[10] * x4 + b13[8] * x2;
  Mat v = x6 * v_high;
  v += b13[6] * x6 + b13[4] * x4 + b13[2] * x2 + b13[0] * ident;
  Mat result = Eigen::PartialPivLU<Mat>(v - u).solve(v + u);
  for (int s = 0; s < squarings; ++s) result = (result * result).eval();
  return result;
}

}  // namespace optbench::control::detail

namespace optbench::control::detail {
// One Newton-Kleinman step (Kleinman 1968, IEEE TAC 13:114-115): with
// A_c = A - G P, the solution X of A_c'X + X A_c + Q + P G P = 0 replaces P.
// Returns false (P untouched) when the Lyapunov equation is singular.
bool newton_kleinman_step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& g,
                          const Eigen::MatrixXd& q, Eigen::MatrixXd& p);
}  // namespace optbench::control::detail
