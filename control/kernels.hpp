#pragma once
// Templates behind the control toolkit, written once for fixed and dynamic
// Eigen sizes: the public API (control.hpp) instantiates them with
// Eigen::Dynamic, the helicopter fitness with its compile-time sizes, so the
// hot path allocates nothing. Include only from .cpp files (heavy templates).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <Eigen/Dense>

#include "small_gemm.hpp"

namespace optbench::control::kernels {

// Why a Riccati solve failed; `ok` when P is the stabilising solution.
enum class CareStatus {
  ok,
  weight_not_positive_definite,  // R is not symmetric positive definite
  singular_iterate,  // a sign-function iterate is singular: eigenvalue on the imaginary axis
  not_converged,     // the sign iteration did not settle (eigenvalues near the axis)
  ill_conditioned_subspace,  // [W12; W22+I] rank deficient: no stabilising solution
  non_finite,                // overflow somewhere
  not_stabilising            // A - G P has an eigenvalue with real part >= 0
};

inline constexpr int twice(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : 2 * n; }

template <class Derived>
double norm1(const Eigen::MatrixBase<Derived>& a) {
  return a.cwiseAbs().colwise().sum().maxCoeff();
}

// True when every entry is finite (an exponent field not all ones), the
// answer of Eigen's allFinite(), which tests one entry at a time with a
// branch each; this loop is one OR-reduction the compiler vectorises, which
// matters for the 24 x 22 sign-function iterate checked every step.
template <class Derived>
bool all_finite(const Eigen::PlainObjectBase<Derived>& a) {
  constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
  const double* x = a.data();
  std::uint64_t not_finite = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    not_finite |=
        static_cast<std::uint64_t>((std::bit_cast<std::uint64_t>(x[i]) & exponent) == exponent);
  return not_finite == 0;
}

// Relative residual of A'P + PA - PGP + Q (Frobenius norms), scaled by the
// sum of the norms of its terms (problems/helicopter/DEFINITION.md section 5).
// The products go through square_product (below): Eigen's blocked GEMM,
// which fixed 11 x 11 products otherwise take, packs both operands per call.
template <int N>
Eigen::Matrix<double, N, N> square_product(const Eigen::Matrix<double, N, N>& a,
                                           const Eigen::Matrix<double, N, N>& b);

template <int N>
double care_relative_residual(const Eigen::Matrix<double, N, N>& a,
                              const Eigen::Matrix<double, N, N>& g,
                              const Eigen::Matrix<double, N, N>& q,
                              const Eigen::Matrix<double, N, N>& p) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat at_p = square_product<N>(a.transpose(), p);
  const Mat pgp = square_product<N>(square_product<N>(p, g), p);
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

// Step k of partial pivoting over rows k..n-1 (Higham 2002, section 9.1): the
// row p with the largest |a(p, k)| (the first of equals) is swapped into row
// k; `largest` = |a(k, k)| after the swap. Returns p, or -1 (nothing swapped)
// when that pivot is zero or not finite. The largest magnitude is found by a
// (vectorised) maximum and then its first row by an equality scan: the row
// a running comparison would pick, without a data-dependent branch per row.
template <class Dense>
int partial_pivot(Dense& a, int k, int n, double& largest) {
  largest = a.col(k).segment(k, n - k).cwiseAbs().maxCoeff();
  if (!(largest > 0.0) || !std::isfinite(largest)) return -1;
  int p = k;
  while (std::abs(a(p, k)) != largest) ++p;
  if (p != k) a.row(k).swap(a.row(p));
  return p;
}

// In-place inverse by Gauss-Jordan elimination with partial pivoting (Higham,
// "Accuracy and Stability of Numerical Algorithms", 2nd ed. 2002, section
// 14.4): n^3 multiply-adds as rank-1 updates of whole columns, against
// ~4n^3/3 for LU plus two triangular solves, and log|det| from the pivots on
// the way. Returns false (a left in an unspecified state) for a zero or
// non-finite pivot.
template <int N>
bool gauss_jordan_inverse(Eigen::Matrix<double, N, N>& a, double& log_abs_det) {
  const int n = static_cast<int>(a.rows());
  Eigen::Matrix<int, N, 1> swapped_with(n);
  Eigen::Matrix<double, N, 1> column(n);
  Eigen::Matrix<double, 1, N> pivot_row(n);
  log_abs_det = 0.0;
  for (int k = 0; k < n; ++k) {
    double largest = 0.0;
    const int p = partial_pivot(a, k, n, largest);
    if (p < 0) return false;
    swapped_with(k) = p;
    const double pivot = a(k, k);
    log_abs_det += std::log(largest);
    a(k, k) = 1.0;
    pivot_row = a.row(k) / pivot;
    column = a.col(k);
    column(k) = 0.0;
    a.col(k).setZero();
    a.noalias() -= column * pivot_row;
    a.row(k) = pivot_row;
  }
  for (int k = n - 1; k >= 0; --k)
    if (swapped_with(k) != k) a.col(k).swap(a.col(swapped_with(k)));
  return true;
}

// log(x_0 x_1 ... x_{n-1}) for positive finite x with one logarithm instead
// of n: the binary exponents are summed exactly and the mantissas, each in
// [1/2, 1), multiplied and renormalised as they go (no overflow or
// underflow whatever n). Differs from the sum of the n logarithms at
// rounding level.
inline double log_of_product(const double* x, int n) {
  double mantissa = 1.0;
  long exponent = 0;
  for (int i = 0; i < n; ++i) {
    int own = 0, carried = 0;
    const double fraction = std::frexp(x[i], &own);
    mantissa = std::frexp(mantissa * fraction, &carried);
    exponent += own + carried;
  }
  return std::log(mantissa) + static_cast<double>(exponent) * 0.69314718055994530942;
}

// Rows of fixed-size storage rounded up to whole 64-byte vectors, so that a
// column of a padded matrix is a whole number of AVX-512 (or AVX2, SSE2)
// registers and its columns stay aligned: the padding rows hold zeros.
inline constexpr int padded_rows(int n) {
  return n == Eigen::Dynamic ? Eigen::Dynamic : (n + 7) / 8 * 8;
}

// The Gauss-Jordan inverse above on padded storage: the top-left n x n block
// of `a` (n = columns; rows n.. are zero and stay zero) is inverted in place.
// The same operations in the same order, with whole-register column updates
// instead of a scalar tail per column (22 rows: 3 zmm instead of 2 zmm plus
// a ymm and a pair).
// log_abs_det is accumulated only when `want_log_det` (its logarithms are a
// tenth of the inverse's cost, and the sign iteration needs them only while
// it scales).
// Builds below AVX-512 run it by the processor's kernel (dispatch.hpp) where
// it has one: the same operations, with the fused column updates of the
// AVX-512 builds.
template <int P, int N>
bool gauss_jordan_inverse_padded(Eigen::Matrix<double, P, N>& a, double& log_abs_det,
                                 bool want_log_det = true) {
  static_assert(P != Eigen::Dynamic && N != Eigen::Dynamic && P >= N, "fixed padded storage");
  if constexpr (!small_gemm_inline) {
    double largest[N];
    const Dispatched run = gauss_jordan_padded_with(processor_kernels(), a.data(), P, N, largest);
    if (run == Dispatched::refused) return false;
    if (run == Dispatched::done) {
      log_abs_det = want_log_det ? log_of_product(largest, N) : 0.0;
      return true;
    }
  }
  using Column = Eigen::Matrix<double, P, 1>;
  int swapped_with[N];
  double pivot_row[N];
  double pivot_size[N];
  for (int k = 0; k < N; ++k) {
    const int p = partial_pivot(a, k, N, pivot_size[k]);
    if (p < 0) return false;
    swapped_with[k] = p;
    const double pivot = a(k, k);
    a(k, k) = 1.0;
    for (int j = 0; j < N; ++j) pivot_row[j] = a(k, j) / pivot;
    Column column = a.col(k);
    column(k) = 0.0;
    a.col(k).setZero();
    for (int j = 0; j < N; ++j) a.col(j) -= pivot_row[j] * column;
    for (int j = 0; j < N; ++j) a(k, j) = pivot_row[j];
  }
  for (int k = N - 1; k >= 0; --k)
    if (swapped_with[k] != k) a.col(k).swap(a.col(swapped_with[k]));
  log_abs_det = want_log_det ? log_of_product(pivot_size, N) : 0.0;
  return true;
}

// a^-1 b for a general square a. Fixed sizes invert a by the padded
// Gauss-Jordan elimination above and multiply (n^3 + n^2 m multiply-adds in
// whole-register column updates: for 20 x 20 with 20 right-hand sides about
// a third of the time of Eigen's PartialPivLU and its blocked triangular
// solves, measured); dynamic sizes, and a zero or non-finite pivot, go
// through PartialPivLU as before.
template <int N, int M>
Eigen::Matrix<double, N, M> solve_general(const Eigen::Matrix<double, N, N>& a,
                                          const Eigen::Matrix<double, N, M>& b) {
  if constexpr (N != Eigen::Dynamic) {
    Eigen::Matrix<double, padded_rows(N), N> inverse;
    inverse.setZero();
    inverse.template topRows<N>() = a;
    double unused = 0.0;
    if (gauss_jordan_inverse_padded<padded_rows(N), N>(inverse, unused, false)) {
      Eigen::Matrix<double, N, M> x;
      if constexpr (N <= 24 && M != Eigen::Dynamic) {
        if (small_gemm(N, N, M, inverse.data(), inverse.outerStride(), b.data(), N, x.data(), N))
          return x;
      }
      x.noalias() = inverse.template topRows<N>() * b;
      return x;
    }
  }
  return Eigen::PartialPivLU<Eigen::Matrix<double, N, N>>(a).solve(b);
}

// Least-squares solution x of min ||A x - B||_F for fixed-size A (Rows x N,
// Rows >= N, any trailing zero rows of padding) by Householder QR with
// column pivoting (Golub & Van Loan, "Matrix Computations", 4th ed. 2013,
// section 5.4.2: at step k the column of largest norm over rows k.. is
// moved to position k; the norms are recomputed, not downdated, which at
// these sizes costs a few vector operations). Each reflector is applied to
// A and B as whole padded columns (rows above k masked to zero), so every
// update is a few full-register operations; Eigen's ColPivHouseholderQR,
// which this replaces on the fixed-size path, works on shrinking blocks and
// took 8 % of a helicopter fitness evaluation. Returns false when A is
// rank deficient by the rule of Eigen's ColPivHouseholderQR::rank(): some
// |R_kk| <= threshold * max_j |R_jj| (or a zero or non-finite column).
// GCC 12 reports "'__Y' is used uninitialized" inside its own AVX-512
// headers when Eigen's 8-wide reductions (dot, squaredNorm) are inlined
// here (the deliberate `__Y = __Y` idiom of _mm256_undefined_pd, a false
// positive fixed in GCC 13); silenced for this function only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
template <int Rows, int N, int M>
bool least_squares_colpiv(Eigen::Matrix<double, Rows, N> a, Eigen::Matrix<double, Rows, M> b,
                          double threshold, Eigen::Matrix<double, N, M>& x) {
  static_assert(Rows != Eigen::Dynamic && N != Eigen::Dynamic && M != Eigen::Dynamic && Rows >= N,
                "fixed sizes");
  using Column = Eigen::Matrix<double, Rows, 1>;
  int column_at[N];  // column_at[k]: the column of A moved to position k
  double diagonal[N];
  for (int k = 0; k < N; ++k) column_at[k] = k;
  Column below = Column::Ones();  // 1 on rows k.., 0 above
  double largest_diagonal = 0.0;
  for (int k = 0; k < N; ++k) {
    int best = k;
    double best_norm2 = -1.0;
    for (int j = k; j < N; ++j) {
      const double norm2 = a.col(j).cwiseProduct(below).squaredNorm();
      if (norm2 > best_norm2) {
        best_norm2 = norm2;
        best = j;
      }
    }
    if (best != k) {
      a.col(k).swap(a.col(best));
      std::swap(column_at[k], column_at[best]);
    }
    Column v = a.col(k).cwiseProduct(below);
    const double norm = std::sqrt(v.squaredNorm());
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    const double alpha = v(k) > 0.0 ? -norm : norm;
    v(k) -= alpha;
    // 2 / |v|^2 = -1 / (alpha v_k): |v|^2 = 2 norm (norm + |x_k|) = -2 alpha v_k.
    const double beta = -1.0 / (alpha * v(k));
    diagonal[k] = alpha;
    largest_diagonal = std::max(largest_diagonal, norm);
    for (int j = k + 1; j < N; ++j) a.col(j) -= (beta * v.dot(a.col(j))) * v;
    for (int j = 0; j < M; ++j) b.col(j) -= (beta * v.dot(b.col(j))) * v;
    below(k) = 0.0;
  }
  for (int k = 0; k < N; ++k)
    if (!(std::abs(diagonal[k]) > threshold * largest_diagonal)) return false;
  // R y = (Q'B)(0..N-1) by back substitution; R(k, j) = a(k, j) above the diagonal.
  Eigen::Matrix<double, N, M> y = b.template topRows<N>();
  for (int k = N - 1; k >= 0; --k) {
    for (int j = k + 1; j < N; ++j) y.row(k) -= a(k, j) * y.row(j);
    y.row(k) /= diagonal[k];
  }
  for (int k = 0; k < N; ++k) x.row(column_at[k]) = y.row(k);
  return true;
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif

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
                              const Eigen::Matrix<double, M, M>& r, Eigen::Matrix<double, N, N>& p,
                              Eigen::Matrix<double, N, N>& g_out, int& iterations,
                              const SignIterationSettings& settings = {}) {
  constexpr int H = twice(N);
  using Mat = Eigen::Matrix<double, N, N>;
  using HMat = Eigen::Matrix<double, H, H>;
  const Eigen::Index n = a.rows();
  iterations = 0;

  Eigen::LLT<Eigen::Matrix<double, M, M>> r_factor(r);
  if (r_factor.info() != Eigen::Success) return CareStatus::weight_not_positive_definite;
  const Eigen::Matrix<double, M, N> r_inv_bt = r_factor.solve(b.transpose());
  g_out.noalias() = b.lazyProduct(r_inv_bt);
  g_out = 0.5 * (g_out + g_out.transpose()).eval();

  HMat z(2 * n, 2 * n);
  z.topLeftCorner(n, n) = a;
  z.topRightCorner(n, n) = -g_out;
  z.bottomLeftCorner(n, n) = -q;
  z.bottomRightCorner(n, n) = -a.transpose();

  // Fixed sizes iterate on zero-padded storage (padded_rows), dynamic ones
  // on the matrix itself; the arithmetic is the same.
  constexpr int Rows = H == Eigen::Dynamic ? Eigen::Dynamic : padded_rows(H);
  using Iterate = Eigen::Matrix<double, Rows, H>;
  Iterate work = Iterate::Zero(Rows == Eigen::Dynamic ? 2 * n : Rows, 2 * n);
  work.topRows(2 * n) = z;
  bool scaling = true;
  bool converged = false;
  bool final_step = false;
  // Two buffers whose roles alternate (Z_k and Z_k^-1 -> Z_{k+1}), so no
  // iterate is copied or swapped element by element.
  Iterate other(work.rows(), 2 * n);
  Iterate* current = &work;
  Iterate* next = &other;
  for (int k = 0; k < settings.max_iterations; ++k) {
    iterations = k + 1;
    // log|det Z| from the pivots: the determinant itself over/underflows.
    double log_abs_det = 0.0;
    *next = *current;
    bool inverted;
    if constexpr (Rows == Eigen::Dynamic)
      inverted = gauss_jordan_inverse<H>(*next, log_abs_det);
    else
      inverted = gauss_jordan_inverse_padded<Rows, H>(*next, log_abs_det, scaling);
    if (!inverted) return CareStatus::singular_iterate;
    const double c = scaling ? std::exp(-log_abs_det / static_cast<double>(2 * n)) : 1.0;
    // One pass over the columns: Z_{k+1} = (Z_k^-1 / c + c Z_k) / 2 in place
    // of the inverse, with the 1-norms of Z_k^-1 (for the error estimate
    // below, once scaling is off), of Z_{k+1} and of Z_{k+1} - Z_k.
    const double alpha = 0.5 / c, beta = 0.5 * c;
    double inverse_norm = 0.0, next_norm = 0.0, step = 0.0;
    for (Eigen::Index j = 0; j < 2 * n; ++j) {
      auto column = next->col(j);
      const auto previous = current->col(j);
      if (!scaling) inverse_norm = std::max(inverse_norm, column.cwiseAbs().sum());
      column = alpha * column + beta * previous;
      next_norm = std::max(next_norm, column.cwiseAbs().sum());
      step = std::max(step, (column - previous).cwiseAbs().sum());
    }
    if (!all_finite(*next)) return CareStatus::non_finite;
    const double change = step / next_norm;
    std::swap(current, next);
    // Unscaled Newton: Z_{k+1} - S = Z_k^-1 (Z_k - S)^2 / 2, and ||Z_k - S|| is
    // about ||Z_{k+1} - Z_k|| once converging, so the relative error of Z_{k+1}
    // is about ||Z_k^-1|| step^2 / (2 ||Z_{k+1}||): below the tolerance, Z_{k+1}
    // is accepted without the step that would only confirm it (Higham,
    // "Functions of Matrices", SIAM 2008, section 5.8).
    const bool predicted_converged =
        !scaling && 0.5 * inverse_norm * step * step <= settings.tolerance * next_norm;
    if (change <= settings.tolerance || final_step || predicted_converged) {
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
  z = current->topRows(2 * n);

  // Rank below n: the stable subspace is not a graph [I; P] (no stabilising
  // solution, e.g. an unstabilisable mode).
  constexpr double rank_threshold = 1e-10;
  using Stack = Eigen::Matrix<double, Rows, N>;
  Stack lhs = Stack::Zero(work.rows(), n);
  Stack rhs = Stack::Zero(work.rows(), n);
  lhs.topRows(n) = z.topRightCorner(n, n);
  lhs.middleRows(n, n) = z.bottomRightCorner(n, n) + Mat::Identity(n, n);
  rhs.topRows(n) = -(z.topLeftCorner(n, n) + Mat::Identity(n, n));
  rhs.middleRows(n, n) = -z.bottomLeftCorner(n, n);
  if constexpr (Rows == Eigen::Dynamic) {
    Eigen::ColPivHouseholderQR<Stack> qr(lhs);
    qr.setThreshold(rank_threshold);
    if (qr.rank() < n) return CareStatus::ill_conditioned_subspace;
    p = qr.solve(rhs);
  } else {
    if (!least_squares_colpiv<Rows, N, N>(lhs, rhs, rank_threshold, p))
      return CareStatus::ill_conditioned_subspace;
  }
  p = 0.5 * (p + p.transpose()).eval();
  if (!all_finite(p)) return CareStatus::non_finite;
  return CareStatus::ok;
}

// Reduces h to upper Hessenberg form in place by Householder similarity
// transformations (Golub & Van Loan, "Matrix Computations", 4th ed. 2013,
// Algorithm 7.4.2); the reflectors are not kept (eigenvalues only).
template <int N>
void hessenberg_in_place(Eigen::Matrix<double, N, N>& h) {
  const int n = static_cast<int>(h.rows());
  Eigen::Matrix<double, N, 1> v(n), w(n);
  for (int k = 0; k + 2 < n; ++k) {
    const int m = n - k - 1;  // length of the reflector
    double tail = 0.0;
    for (int i = 1; i < m; ++i) tail += h(k + 1 + i, k) * h(k + 1 + i, k);
    if (tail == 0.0) continue;  // column already reduced
    const double x0 = h(k + 1, k);
    const double norm = std::sqrt(x0 * x0 + tail);
    const double alpha = x0 > 0.0 ? -norm : norm;
    v(0) = x0 - alpha;
    for (int i = 1; i < m; ++i) v(i) = h(k + 1 + i, k);
    const double beta = 2.0 / (v(0) * v(0) + tail);
    // From the left on rows k+1.., columns k+1.. (column k is set exactly).
    for (int j = k + 1; j < n; ++j) {
      double s = 0.0;
      for (int i = 0; i < m; ++i) s += v(i) * h(k + 1 + i, j);
      s *= beta;
      for (int i = 0; i < m; ++i) h(k + 1 + i, j) -= s * v(i);
    }
    h(k + 1, k) = alpha;
    for (int i = 1; i < m; ++i) h(k + 1 + i, k) = 0.0;
    // From the right on columns k+1.., all rows: w = H v, H -= beta w v'.
    w.setZero();
    for (int j = 0; j < m; ++j) w += v(j) * h.col(k + 1 + j);
    for (int j = 0; j < m; ++j) h.col(k + 1 + j) -= (beta * v(j)) * w;
  }
}

// Larger real part of the two eigenvalues of [a b; c d] (the standardisation
// of LAPACK's dlanv2 avoids cancellation in the real case).
inline double max_real_eigenvalue_2x2(double a, double b, double c, double d) {
  const double p = 0.5 * (a - d);
  const double disc = p * p + b * c;
  if (disc < 0.0) return 0.5 * (a + d);  // complex pair
  const double z = p + std::copysign(std::sqrt(disc), p);
  if (z == 0.0) return 0.5 * (a + d);  // a == d and bc == 0
  return std::max(d + z, d - (b / z) * c);
}

// Largest real part of the eigenvalues of a real square matrix: Hessenberg
// reduction, then Francis double-shift QR steps applied to the active
// unreduced window only, which is all that eigenvalues without Schur vectors
// need (Golub & Van Loan 2013, Algorithms 7.5.1-7.5.2; the window
// restriction, deflation test and exceptional shifts after 10 and 20
// iterations as in LAPACK's dlahqr, Anderson et al., "LAPACK Users' Guide",
// 3rd ed., SIAM 1999). About 2x faster than Eigen::EigenSolver for the
// 11- and 20-state loops of the helicopter fitness, which only needs the
// largest real part. Returns +inf for a non-finite input or when a window
// does not deflate within dlahqr's budget of 30 max(10, n) steps, so callers
// see "unstable".
template <int N>
double max_real_eigenvalue(const Eigen::Matrix<double, N, N>& a) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(a.rows());
  if (n == 0) return -inf;
  if (!all_finite(a)) return inf;
  Eigen::Matrix<double, N, N> h = a;
  hessenberg_in_place<N>(h);
  const double eps = std::numeric_limits<double>::epsilon();
  const double scale = norm1(h);
  if (scale == 0.0) return 0.0;
  double largest = -inf;
  int hi = n - 1;
  int iterations = 0;  // since the last deflation
  const int budget = 30 * std::max(10, n);
  while (hi >= 0) {
    // Deflation: the lowest l whose subdiagonal entry is negligible.
    int l = hi;
    for (; l > 0; --l) {
      double s = std::abs(h(l - 1, l - 1)) + std::abs(h(l, l));
      if (s == 0.0) s = scale;
      if (std::abs(h(l, l - 1)) <= eps * s) {
        h(l, l - 1) = 0.0;
        break;
      }
    }
    if (l == hi) {
      largest = std::max(largest, h(hi, hi));
      --hi;
      iterations = 0;
      continue;
    }
    if (l == hi - 1) {
      largest = std::max(largest, max_real_eigenvalue_2x2(h(hi - 1, hi - 1), h(hi - 1, hi),
                                                          h(hi, hi - 1), h(hi, hi)));
      hi -= 2;
      iterations = 0;
      continue;
    }
    if (++iterations > budget) return inf;
    // Sum and product of the two shifts: the eigenvalues of the trailing 2x2
    // block, or, every 10th step without deflation, dlahqr's exceptional
    // shifts, alternately from the bottom and the top of the window (they
    // break the cycles that plain Francis steps can fall into, e.g. with
    // repeated eigenvalues).
    double shift_sum, shift_product;
    if (iterations % 10 == 0) {
      const bool from_top = iterations % 20 == 0;
      const double w = from_top ? std::abs(h(l + 1, l)) + std::abs(h(l + 2, l + 1))
                                : std::abs(h(hi, hi - 1)) + std::abs(h(hi - 1, hi - 2));
      const double centre = (from_top ? h(l, l) : h(hi, hi)) + 0.75 * w;
      shift_sum = 2.0 * centre;
      shift_product = centre * centre + 0.4375 * w * w;
    } else {
      shift_sum = h(hi - 1, hi - 1) + h(hi, hi);
      shift_product = h(hi - 1, hi - 1) * h(hi, hi) - h(hi - 1, hi) * h(hi, hi - 1);
    }
    // First column of (H - s1 I)(H - s2 I) on the window (GVL Alg. 7.5.1).
    double x = h(l, l) * h(l, l) + h(l, l + 1) * h(l + 1, l) - shift_sum * h(l, l) + shift_product;
    double y = h(l + 1, l) * (h(l, l) + h(l + 1, l + 1) - shift_sum);
    double z = h(l + 1, l) * h(l + 2, l + 1);
    for (int k = l; k <= hi - 1; ++k) {
      const bool three = k < hi - 1;  // 3x3 reflectors, then one 2x2 at the end
      if (!three) z = 0.0;
      // The reflector is invariant to the scale of (x, y, z); scaling by
      // their size (three divisions on the sweep's critical path) is needed
      // only where squares could overflow or underflow.
      const double size = std::abs(x) + std::abs(y) + std::abs(z);
      if (size != 0.0 && !(size > 1e-150 && size < 1e150)) {
        x /= size;
        y /= size;
        z /= size;
      }
      const double norm = std::sqrt(x * x + y * y + z * z);
      if (norm == 0.0 || (y == 0.0 && z == 0.0)) {
        if (k + 1 <= hi - 1) {
          x = h(k + 1, k);
          y = h(k + 2, k);
          if (k + 3 <= hi) z = h(k + 3, k);
        }
        continue;
      }
      const double alpha = x > 0.0 ? -norm : norm;
      const double v0 = x - alpha;
      // 2 / |v|^2 with |v|^2 = v0^2 + y^2 + z^2 = -2 alpha v0 (alpha = -sign(x) norm,
      // so |v0| >= norm: no cancellation), one division off the chain of squares.
      const double beta = -1.0 / (alpha * v0);
      const int first_column = std::max(l, k - 1);
      for (int j = first_column; j <= hi; ++j) {
        double s = v0 * h(k, j) + y * h(k + 1, j);
        if (three) s += z * h(k + 2, j);
        s *= beta;
        h(k, j) -= s * v0;
        h(k + 1, j) -= s * y;
        if (three) h(k + 2, j) -= s * z;
      }
      if (k > l) {
        // The bulge column is now exactly [alpha*size; 0; 0].
        h(k + 1, k - 1) = 0.0;
        if (three) h(k + 2, k - 1) = 0.0;
      }
      const int last_row = std::min(k + 3, hi);
      for (int i = l; i <= last_row; ++i) {
        double s = h(i, k) * v0 + h(i, k + 1) * y;
        if (three) s += h(i, k + 2) * z;
        s *= beta;
        h(i, k) -= s * v0;
        h(i, k + 1) -= s * y;
        if (three) h(i, k + 2) -= s * z;
      }
      if (k + 1 <= hi - 1) {
        x = h(k + 1, k);
        y = h(k + 2, k);
        if (k + 3 <= hi) z = h(k + 3, k);
      }
    }
  }
  return largest;
}

// a * b. Fixed sizes up to 24 go through small_gemm.hpp's register kernel
// (Eigen's blocked GEMM repacks both operands on every call, which at these
// sizes costs more than the arithmetic): inline on AVX-512 builds, the
// processor's on others; dynamic sizes, and processors without AVX2 + FMA,
// use Eigen's product.
template <int N>
Eigen::Matrix<double, N, N> square_product(const Eigen::Matrix<double, N, N>& a,
                                           const Eigen::Matrix<double, N, N>& b) {
  if constexpr (N != Eigen::Dynamic && N <= 24) {
    Eigen::Matrix<double, N, N> c;
    if (small_gemm(N, N, N, a.data(), N, b.data(), N, c.data(), N)) return c;
  }
  return a * b;
}

// Largest real part of the eigenvalues of a, from a power of its transition
// matrix instead of all eigenvalues. For E = exp(a h) (any h > 0) every
// eigenvalue mu = exp(lambda h) has |mu| = exp(h Re lambda), so the
// eigenvalues of E of largest modulus are exactly those of a with the largest
// real part, and the columns of E^m approach their invariant subspace as m
// grows (subspace iteration; Golub & Van Loan 2013, section 7.3.2), the
// others' share falling like exp(-h m gap) with gap the distance in real
// part to the next eigenvalue. `power` is E^m for some m >= 1; it is
// squared (m -> 2m), each square rescaled by a power of two (exact), at most
// max_squarings times. After each square, Rayleigh-Ritz on a itself: q1 the
// largest column, q2 the largest column of the part orthogonal to q1, and
// T = Q' a Q. The Ritz values are accepted when the residual
// ||a Q - Q T||_F (or ||a q1 - t q1|| for one real eigenvalue) is at most
// 1e-14 ||a||_F on two successive squares, and the second is returned. They
// are then exact eigenvalues of a matrix that close to a (a Q - Q T = R
// gives (a - R Q') Q = Q T), the same backward error as the QR algorithm's up
// to a small factor, and they include the rightmost ones, since the subspace
// is the limit of the subspace iteration. nullopt when that does not happen
// within max_squarings (two rightmost groups with the same real part, a gap
// too small for the horizon, a non-finite a or power): callers then use
// max_real_eigenvalue. GCC 12's false positive of least_squares_colpiv
// (Eigen's 8-wide reductions) is silenced here too, for this function only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
template <int N>
std::optional<double> rightmost_real_part(const Eigen::Matrix<double, N, N>& a,
                                          Eigen::Matrix<double, N, N> power, int max_squarings) {
  using Vec = Eigen::Matrix<double, N, 1>;
  constexpr double tolerance = 1e-14;
  const double threshold = tolerance * a.norm();
  if (!(threshold > 0.0) || !std::isfinite(threshold)) return std::nullopt;
  bool converged_before = false;
  for (int k = 0; k <= max_squarings; ++k) {
    if (k > 0) power = square_product<N>(power, power);
    const double size = norm1(power);
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    power *= std::ldexp(1.0, -std::ilogb(size));
    Eigen::Index first = 0;
    power.colwise().squaredNorm().maxCoeff(&first);
    const Vec q1 = power.col(first).normalized();
    const Vec a_q1 = a * q1;
    const double t11 = q1.dot(a_q1);
    double candidate;
    if ((a_q1 - t11 * q1).norm() <= threshold) {
      candidate = t11;  // one real eigenvalue
    } else {
      const Eigen::Matrix<double, N, N> rest = power - q1 * (q1.transpose() * power);
      Eigen::Index second = 0;
      rest.colwise().squaredNorm().maxCoeff(&second);
      Vec q2 = rest.col(second);
      q2 -= q1.dot(q2) * q1;  // reorthogonalised once
      const double q2_norm = q2.norm();
      if (!(q2_norm > 0.0)) {
        converged_before = false;
        continue;
      }
      q2 /= q2_norm;
      const Vec a_q2 = a * q2;
      const double t12 = q1.dot(a_q2), t21 = q2.dot(a_q1), t22 = q2.dot(a_q2);
      const double residual = std::sqrt((a_q1 - t11 * q1 - t21 * q2).squaredNorm() +
                                        (a_q2 - t12 * q1 - t22 * q2).squaredNorm());
      if (!(residual <= threshold)) {
        converged_before = false;
        continue;
      }
      candidate = max_real_eigenvalue_2x2(t11, t12, t21, t22);
    }
    if (converged_before) return candidate;
    converged_before = true;
  }
  return std::nullopt;
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif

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
    const Mat x2 = square_product<N>(x, x);
    Mat even_power = ident;
    Mat u_inner = bc[1] * ident;
    Mat v = bc[0] * ident;
    for (int j = 2; j <= degree; j += 2) {
      even_power = square_product<N>(even_power, x2);
      v += bc[j] * even_power;
      u_inner += bc[j + 1] * even_power;
    }
    const Mat u = square_product<N>(x, u_inner);
    return Mat(solve_general<N, N>(v - u, v + u));
  };

  static constexpr double b3[] = {120.0, 60.0, 12.0, 1.0};
  static constexpr double b5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
  static constexpr double b7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                                  25200.0,    1512.0,    56.0,      1.0};
  static constexpr double b9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0,
                                  30270240.0,    2162160.0,    110880.0,     3960.0,
                                  90.0,          1.0};
  static constexpr double b13[] = {64764752532480000.0,
                                   32382376266240000.0,
                                   7771770303897600.0,
                                   1187353796428800.0,
                                   129060195264000.0,
                                   10559470521600.0,
                                   670442572800.0,
                                   33522128640.0,
                                   1323241920.0,
                                   40840800.0,
                                   960960.0,
                                   16380.0,
                                   182.0,
                                   1.0};
  if (norm <= 1.495585217958292e-2) return pade_low(b3, 3, a);
  if (norm <= 2.539398330063230e-1) return pade_low(b5, 5, a);
  if (norm <= 9.504178996162932e-1) return pade_low(b7, 7, a);
  if (norm <= 2.097847961257068e0) return pade_low(b9, 9, a);

  constexpr double theta13 = 5.371920351148152e0;
  int squarings = 0;
  if (norm > theta13) squarings = static_cast<int>(std::ceil(std::log2(norm / theta13)));
  const Mat x = a * std::ldexp(1.0, -squarings);
  const Mat x2 = square_product<N>(x, x);
  const Mat x4 = square_product<N>(x2, x2);
  const Mat x6 = square_product<N>(x4, x2);
  const Mat u_high = b13[13] * x6 + b13[11] * x4 + b13[9] * x2;
  const Mat u_low = b13[7] * x6 + b13[5] * x4 + b13[3] * x2 + b13[1] * ident;
  Mat u_inner = square_product<N>(x6, u_high);
  u_inner += u_low;
  const Mat u = square_product<N>(x, u_inner);
  const Mat v_high = b13[12] * x6 + b13[10] * x4 + b13[8] * x2;
  Mat v = square_product<N>(x6, v_high);
  v += b13[6] * x6 + b13[4] * x4 + b13[2] * x2 + b13[0] * ident;
  Mat result = solve_general<N, N>(v - u, v + u);
  for (int s = 0; s < squarings; ++s) result = square_product<N>(result, result);
  return result;
}

// True when powers of the Cayley transform C = (I - t a)^-1 (I + t a),
// t = 1/||a||_1, prove every eigenvalue of a to have a negative real part:
// C has the eigenvalues (1 + t lambda) / (1 - t lambda), of modulus below 1
// exactly when Re lambda < 0 (the map takes the open left half plane onto
// the open unit disc; it is the [1/1] Pade approximant of exp(2 t lambda),
// A-stable like every diagonal one), and rho(C) <= ||C^m||^(1/m) in any
// norm, so ||C^m||_1 < 1/2 for some m = 2^k, k <= max_squarings, proves it.
// With t ||a|| = 1 no eigenvalue maps near -1, and a slow mode decays like
// exp(2 t Re lambda) per power: the horizon reaches 2^15 / ||a||_1. One
// solve instead of the exponential's Pade products. False means "not
// proved" (slow modes, large transients, instability, a singular I - t a),
// not "unstable": callers then compute the eigenvalues.
template <int N>
bool proves_hurwitz(const Eigen::Matrix<double, N, N>& a, int max_squarings = 14) {
  const double norm = norm1(a);
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat scaled = a / norm;
  const Mat identity = Mat::Identity(a.rows(), a.cols());
  Mat power = solve_general<N, N>(identity - scaled, identity + scaled);
  for (int k = 0; k <= max_squarings; ++k) {
    if (k > 0) power = square_product<N>(power, power);
    const double power_norm = norm1(power);
    if (power_norm < 0.5) return true;
    if (!(power_norm < 1e150)) return false;  // growing (or NaN): leave it to the eigenvalues
  }
  return false;
}

}  // namespace optbench::control::kernels

namespace optbench::control::kernels {
// One Newton-Kleinman step (Kleinman 1968, IEEE TAC 13:114-115): with
// A_c = A - G P, the solution X of A_c'X + X A_c + Q + P G P = 0 replaces P.
// Returns false (P untouched) when the Lyapunov equation is singular.
bool newton_kleinman_step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& g,
                          const Eigen::MatrixXd& q, Eigen::MatrixXd& p);
}  // namespace optbench::control::kernels
