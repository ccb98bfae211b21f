// The fixed-size kernels behind the helicopter fitness (control/kernels.hpp)
// against Eigen's general routines and closed forms.
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "../../control/control.hpp"
#include "../../control/kernels.hpp"
#include "../../core/rng.hpp"

namespace {
namespace ck = optbench::control::kernels;
using Dyn = Eigen::MatrixXd;

// Eigen's EigenSolver, through the control library (compiled there once).
double eigen_max_real(const Dyn& a) { return optbench::control::eigenvalues(a).real().maxCoeff(); }

Dyn random_matrix(optbench::Rng& rng, int n, double scale) {
  Dyn a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = scale * rng.normal();
  return a;
}

TEST(MaxRealEigenvalue, MatchesEigenSolverOnRandomMatrices) {
  optbench::Rng rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + trial % 25;
    Dyn a = random_matrix(rng, n, std::pow(10.0, trial % 7 - 3));
    if (trial % 5 == 1)  // sparse: exercises deflation of zero subdiagonals
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          if ((i + 2 * j + trial) % 3 == 0) a(i, j) = 0.0;
    if (trial % 7 == 2) a = (a + a.transpose()).eval();  // real spectrum
    const double scale = std::max(ck::norm1(a), 1e-300);
    const double error = std::abs(ck::max_real_eigenvalue<Eigen::Dynamic>(a) - eigen_max_real(a));
    worst = std::max(worst, error / scale);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(MaxRealEigenvalue, FixedSizeEqualsDynamic) {
  optbench::Rng rng(6);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<double, 20, 20> a = random_matrix(rng, 20, 1.0);
    // Same algorithm; vectorisation differs between fixed and dynamic sizes.
    EXPECT_NEAR(ck::max_real_eigenvalue<20>(a), ck::max_real_eigenvalue<Eigen::Dynamic>(Dyn(a)),
                1e-13 * ck::norm1(a));
  }
}

TEST(MaxRealEigenvalue, KnownSpectra) {
  // Block diagonal rotation-scalings -s +- i w and reals, hidden by a
  // similarity: the largest real part is known exactly.
  optbench::Rng rng(7);
  Dyn d = Dyn::Zero(9, 9);
  const double reals[] = {-0.3, -7.0, -0.05};
  for (int i = 0; i < 3; ++i) {
    const double s = -1.0 - i, w = 2.0 + 3.0 * i;
    d(2 * i, 2 * i) = d(2 * i + 1, 2 * i + 1) = s;
    d(2 * i, 2 * i + 1) = w;
    d(2 * i + 1, 2 * i) = -w;
  }
  for (int i = 0; i < 3; ++i) d(6 + i, 6 + i) = reals[i];
  const Dyn t = random_matrix(rng, 9, 1.0) + 4.0 * Dyn::Identity(9, 9);
  const Dyn a = t * d * t.inverse();
  EXPECT_NEAR(ck::max_real_eigenvalue<Eigen::Dynamic>(a), -0.05, 1e-11);

  // Companion matrix of (s + 1)(s + 2)(s - 0.5)(s^2 + 2s + 5): roots -1, -2, 0.5, -1 +- 2i.
  // Coefficients of s^5 + 4.5 s^4 + 10.5 s^3 + 12.5 s^2 + 0.5 s - 5.
  Dyn c = Dyn::Zero(5, 5);
  const double coefficients[] = {-5.0, 0.5, 12.5, 10.5, 4.5};
  for (int i = 0; i + 1 < 5; ++i) c(i + 1, i) = 1.0;
  for (int i = 0; i < 5; ++i) c(i, 4) = -coefficients[i];
  EXPECT_NEAR(ck::max_real_eigenvalue<Eigen::Dynamic>(c), 0.5, 1e-12);

  // 2x2 blocks directly: real pair, complex pair, defective.
  EXPECT_DOUBLE_EQ(ck::max_real_eigenvalue_2x2(1.0, 2.0, 2.0, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(ck::max_real_eigenvalue_2x2(-1.0, 4.0, -4.0, -1.0), -1.0);
  EXPECT_DOUBLE_EQ(ck::max_real_eigenvalue_2x2(-2.0, 1.0, 0.0, -2.0), -2.0);
  // A nilpotent Jordan block: all eigenvalues 0.
  Dyn jordan = Dyn::Zero(6, 6);
  for (int i = 0; i + 1 < 6; ++i) jordan(i, i + 1) = 1.0;
  EXPECT_EQ(ck::max_real_eigenvalue<Eigen::Dynamic>(jordan), 0.0);
  EXPECT_EQ(ck::max_real_eigenvalue<Eigen::Dynamic>(Dyn::Zero(4, 4)), 0.0);
}

TEST(MaxRealEigenvalue, NonFiniteInputReadsAsUnstable) {
  Dyn a = Dyn::Identity(5, 5) * -1.0;
  a(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ck::max_real_eigenvalue<Eigen::Dynamic>(a), std::numeric_limits<double>::infinity());
  a(2, 3) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(ck::max_real_eigenvalue<Eigen::Dynamic>(a), std::numeric_limits<double>::infinity());
}

// E^m for E = exp(a / 100) and m = 2^5 (any power of the transition
// matrix will do for rightmost_real_part).
Eigen::Matrix<double, 20, 20> transition_power(const Eigen::Matrix<double, 20, 20>& a) {
  Eigen::Matrix<double, 20, 20> power = ck::expm<20>(a * 0.01);
  for (int i = 0; i < 5; ++i) power = (power * power).eval();
  return power;
}

// a = t d t^-1 with d block diagonal (2x2 rotation-scalings s +- i w, and
// reals) and t = U diag(1..2), U orthogonal: a well-conditioned similarity,
// so the eigenvalues are known to rounding.
Eigen::Matrix<double, 20, 20> hidden_spectrum(optbench::Rng& rng,
                                              const std::vector<std::pair<double, double>>& pairs,
                                              const std::vector<double>& reals) {
  Eigen::Matrix<double, 20, 20> d = Eigen::Matrix<double, 20, 20>::Zero();
  int k = 0;
  for (const auto& [s, w] : pairs) {
    d(k, k) = d(k + 1, k + 1) = s;
    d(k, k + 1) = w;
    d(k + 1, k) = -w;
    k += 2;
  }
  for (const double r : reals) d(k, k) = r, ++k;
  EXPECT_EQ(k, 20);
  const Eigen::Matrix<double, 20, 20> u =
      Eigen::HouseholderQR<Dyn>(random_matrix(rng, 20, 1.0)).householderQ();
  Eigen::Matrix<double, 20, 1> scales;
  for (int i = 0; i < 20; ++i) scales(i) = 1.0 + i / 19.0;
  const Eigen::Matrix<double, 20, 20> t = u * scales.asDiagonal();
  return t * d * t.inverse();
}

TEST(RightmostRealPart, KnownSpectra) {
  optbench::Rng rng(17);
  const std::vector<double> left{-3.0, -4.0, -5.0, -6.0, -7.0, -8.0};
  // Rightmost: a complex pair (unstable, stable), then a real eigenvalue.
  const std::vector<std::pair<double, double>> rest{{-1.0, 3.0}, {-2.0, 5.0}, {-2.5, 0.5},
                                                    {-3.5, 9.0}, {-4.5, 1.0}, {-6.5, 2.0}};
  for (const double rightmost : {0.7, -0.3, -0.9}) {
    auto pairs = rest;
    pairs.push_back({rightmost, 4.0});
    const auto a = hidden_spectrum(rng, pairs, left);
    const auto value = ck::rightmost_real_part<20>(a, transition_power(a), 16);
    ASSERT_TRUE(value.has_value()) << rightmost;
    EXPECT_NEAR(*value, rightmost, 1e-11) << rightmost;
  }
  auto reals = left;
  reals.back() = 0.25;  // a real rightmost eigenvalue
  auto pairs = rest;
  pairs.push_back({-0.5, 4.0});
  const auto a = hidden_spectrum(rng, pairs, reals);
  const auto value = ck::rightmost_real_part<20>(a, transition_power(a), 16);
  ASSERT_TRUE(value.has_value());
  EXPECT_NEAR(*value, 0.25, 1e-11);
}

TEST(RightmostRealPart, AgreesWithTheQrAlgorithmOrDeclines) {
  // Random 20x20 matrices shifted so the rightmost real part is near zero
  // (as in the fitness): when the method answers, it agrees with the
  // Francis QR to rounding; it answers for most of them.
  optbench::Rng rng(19);
  int answered = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::Matrix<double, 20, 20> a = random_matrix(rng, 20, 1.0);
    const double qr = ck::max_real_eigenvalue<20>(a);
    a -= (qr + rng.uniform(-0.5, 0.5)) * Eigen::Matrix<double, 20, 20>::Identity();
    const double expected = ck::max_real_eigenvalue<20>(a);
    const auto value = ck::rightmost_real_part<20>(a, transition_power(a), 16);
    if (!value) continue;
    ++answered;
    EXPECT_NEAR(*value, expected, 1e-12 * a.norm()) << trial;
  }
  EXPECT_GT(answered, 300);
}

TEST(RightmostRealPart, DeclinesTiesAndNonFiniteInput) {
  optbench::Rng rng(23);
  // Two complex pairs with the same real part: no two-dimensional subspace
  // holds both, so the method must decline (or be right).
  const auto a = hidden_spectrum(
      rng, {{-0.2, 3.0}, {-0.2, 7.0}, {-1.0, 1.0}, {-2.0, 2.0}, {-3.0, 3.0}, {-4.0, 4.0}},
      {-5.0, -6.0, -7.0, -8.0, -9.0, -10.0, -11.0, -12.0});
  const auto tie = ck::rightmost_real_part<20>(a, transition_power(a), 16);
  if (tie) {
    EXPECT_NEAR(*tie, -0.2, 1e-11);
  }
  Eigen::Matrix<double, 20, 20> bad = a;
  bad(3, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ck::rightmost_real_part<20>(bad, transition_power(a), 16).has_value());
  EXPECT_FALSE(ck::rightmost_real_part<20>(a, transition_power(bad), 16).has_value());
}

TEST(ProvesHurwitz, NeverClaimsAnUnstableOrMarginalMatrix) {
  optbench::Rng rng(9);
  int proved = 0, stable = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 12;
    Dyn a = random_matrix(rng, n, 1.0);
    // Shift so that the spectrum straddles the axis in about half the cases.
    const double shift = eigen_max_real(a) + rng.uniform(-2.0, 0.5);
    a -= shift * Dyn::Identity(n, n);
    const double max_real = eigen_max_real(a);
    const bool claim = ck::proves_hurwitz<Eigen::Dynamic>(a);
    if (max_real >= 0.0) {
      EXPECT_FALSE(claim) << "max Re = " << max_real;
    }
    if (max_real < 0.0) ++stable;
    proved += claim;
  }
  EXPECT_GT(proved, stable / 2);  // it is useful, not only safe
  // Marginal cases: a pure rotation, an integrator, NaN.
  EXPECT_FALSE(ck::proves_hurwitz<Eigen::Dynamic>(Dyn{{0.0, 1.0}, {-1.0, 0.0}}));
  EXPECT_FALSE(ck::proves_hurwitz<Eigen::Dynamic>(Dyn{{-1.0, 0.0}, {0.0, 0.0}}));
  EXPECT_FALSE(ck::proves_hurwitz<Eigen::Dynamic>(
      Dyn{{-1.0, std::numeric_limits<double>::quiet_NaN()}, {0.0, -1.0}}));
  EXPECT_TRUE(ck::proves_hurwitz<Eigen::Dynamic>(Dyn{{-1.0, 100.0}, {0.0, -2.0}}));
}

TEST(GaussJordan, InverseAndLogDeterminant) {
  optbench::Rng rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix<double, 22, 22> a = random_matrix(rng, 22, 1.0);
    a.row(trial % 22) *= std::pow(10.0, trial % 9 - 4);  // badly scaled rows
    Eigen::Matrix<double, 22, 22> inverse = a;
    double log_abs_det = 0.0;
    ASSERT_TRUE(ck::gauss_jordan_inverse<22>(inverse, log_abs_det));
    const double residual = (a * inverse - Eigen::Matrix<double, 22, 22>::Identity()).norm() /
                            (a.norm() * inverse.norm());
    EXPECT_LT(residual, 1e-14);
    const double expected = std::log(std::abs(Eigen::PartialPivLU<Dyn>(Dyn(a)).determinant()));
    EXPECT_NEAR(log_abs_det, expected, 1e-10 * std::max(1.0, std::abs(expected)));
  }
}

TEST(AllFinite, AgreesWithEigenOnEveryKindOfEntry) {
  const double big = std::numeric_limits<double>::max();
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -big,
                             big,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  for (const double x : specials)
    for (int at = 0; at < 24 * 22; at += 37) {
      Eigen::Matrix<double, 24, 22> m = Eigen::Matrix<double, 24, 22>::Constant(-big);
      m(at) = x;
      EXPECT_EQ(ck::all_finite(m), m.allFinite()) << x << " at " << at;
    }
}

TEST(GaussJordan, SingularAndNonFiniteAreRefused) {
  Eigen::Matrix3d a;
  a << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // rank 2
  double log_abs_det = 0.0;
  EXPECT_FALSE(ck::gauss_jordan_inverse<3>(a, log_abs_det));
  Eigen::Matrix3d b = Eigen::Matrix3d::Identity();
  b(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ck::gauss_jordan_inverse<3>(b, log_abs_det));
}

}  // namespace

// The fixed-size least-squares solve of the sign-function Riccati solver
// against Eigen's ColPivHouseholderQR, on full-rank and rank-deficient stacks
// of the solver's shape (22 x 11 in 24 padded rows, 11 right-hand sides).
using Stack = Eigen::Matrix<double, 24, 11>;
bool solve_stack(const Stack& a, const Stack& b, Eigen::Matrix<double, 11, 11>& x) {
  return ck::least_squares_colpiv<24, 11, 11>(a, b, 1e-10, x);
}

TEST(LeastSquaresColPiv, MatchesEigenColPivQr) {
  optbench::Rng rng(11);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Matrix<double, 24, 11> a = Eigen::Matrix<double, 24, 11>::Zero();
    Eigen::Matrix<double, 24, 11> b = Eigen::Matrix<double, 24, 11>::Zero();
    const double scale = std::pow(10.0, trial % 9 - 4);
    for (int i = 0; i < 22; ++i)
      for (int j = 0; j < 11; ++j) {
        a(i, j) = scale * rng.normal() * (j % 3 == 0 ? 1e3 : 1.0);  // uneven column norms
        b(i, j) = rng.normal();
      }
    Eigen::Matrix<double, 11, 11> x;
    ASSERT_TRUE(solve_stack(a, b, x)) << trial;
    const Eigen::Matrix<double, 22, 11> a22 = a.topRows<22>();
    Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 22, 11>> qr(a22);
    const Eigen::Matrix<double, 11, 11> reference =
        qr.solve(Eigen::Matrix<double, 22, 11>(b.topRows<22>()));
    // Forward error bound of a least-squares solve: a few cond(A) eps.
    const double cond = qr.matrixR().diagonal().cwiseAbs().maxCoeff() /
                        qr.matrixR().diagonal().cwiseAbs().minCoeff();
    const double error = (x - reference).norm() / reference.norm();
    worst = std::max(worst, error / cond);
    EXPECT_LT(error, 1e-13 * cond) << trial;
  }
  RecordProperty("worst_error_over_cond", std::to_string(worst));
}

TEST(LeastSquaresColPiv, RefusesRankDeficientAndNonFiniteStacks) {
  optbench::Rng rng(12);
  Eigen::Matrix<double, 24, 11> a = Eigen::Matrix<double, 24, 11>::Zero();
  const Eigen::Matrix<double, 24, 11> b = Eigen::Matrix<double, 24, 11>::Ones();
  for (int i = 0; i < 22; ++i)
    for (int j = 0; j < 11; ++j) a(i, j) = rng.normal();
  Eigen::Matrix<double, 11, 11> x;
  EXPECT_TRUE(solve_stack(a, b, x));
  Eigen::Matrix<double, 24, 11> dependent = a;
  dependent.col(7) = 2.0 * a.col(2) - a.col(4);  // rank 10
  EXPECT_FALSE(solve_stack(dependent, b, x));
  Eigen::Matrix<double, 24, 11> nearly = a;
  nearly.col(5) = a.col(1) + 1e-13 * a.col(3);  // numerically rank 10 at 1e-10
  EXPECT_FALSE(solve_stack(nearly, b, x));
  Eigen::Matrix<double, 24, 11> zero_column = a;
  zero_column.col(0).setZero();
  EXPECT_FALSE(solve_stack(zero_column, b, x));
  Eigen::Matrix<double, 24, 11> not_finite = a;
  not_finite(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(solve_stack(not_finite, b, x));
}

TEST(LogOfProduct, MatchesTheSumOfLogarithmsWithoutOverflow) {
  optbench::Rng rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    double x[40];
    double sum = 0.0;
    const int n = 1 + trial % 40;
    for (int i = 0; i < n; ++i) {
      x[i] = std::exp(rng.uniform(-700.0, 700.0));  // the product over/underflows
      sum += std::log(x[i]);
    }
    EXPECT_NEAR(ck::log_of_product(x, n), sum, 1e-12 * std::max(1.0, std::abs(sum))) << trial;
  }
  const double tiny[] = {std::numeric_limits<double>::denorm_min(), 1.0, 0.5};
  EXPECT_NEAR(ck::log_of_product(tiny, 3),
              std::log(std::numeric_limits<double>::denorm_min()) + std::log(0.5), 1e-12);
}

// The sign iteration stops once its own error estimate is below the
// tolerance (Higham 2008, section 5.8): the P it returns must be as accurate
// as the one from a tolerance a hundred times smaller, which takes the
// extra steps.
TEST(CareSignFunction, StoppingOnTheErrorEstimateKeepsRoundingAccuracy) {
  using M11 = Eigen::Matrix<double, 11, 11>;
  using B11 = Eigen::Matrix<double, 11, 3>;
  optbench::Rng rng(29);
  int solved = 0, fewer = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const M11 a = random_matrix(rng, 11, std::pow(10.0, trial % 3 - 1));
    const B11 b = Dyn(random_matrix(rng, 11, 1.0).leftCols(3));
    const M11 c = random_matrix(rng, 11, 1.0);
    const M11 q = c.transpose() * c + 1e-3 * M11::Identity();
    const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * std::pow(10.0, trial % 5 - 2);
    M11 p, p_strict, g;
    int iterations = 0, strict_iterations = 0;
    if (ck::care_sign_function<11, 3>(a, b, q, r, p, g, iterations) != ck::CareStatus::ok) continue;
    ck::SignIterationSettings strict;
    strict.tolerance = 1e-15;
    const auto strict_status =
        ck::care_sign_function<11, 3>(a, b, q, r, p_strict, g, strict_iterations, strict);
    ASSERT_EQ(strict_status, ck::CareStatus::ok) << trial;
    ++solved;
    if (iterations < strict_iterations) ++fewer;
    // P agrees with the strict solution to well within the conditioning of
    // these random problems, and its residual is as small up to a factor
    // (measured: median ratio 1.0, largest 2.9 over these trials).
    EXPECT_LE((p - p_strict).cwiseAbs().maxCoeff(), 1e-10 * p_strict.cwiseAbs().maxCoeff())
        << trial;
    EXPECT_LE(ck::care_relative_residual<11>(a, g, q, p),
              4.0 * ck::care_relative_residual<11>(a, g, q, p_strict) + 1e-14)
        << trial;
  }
  EXPECT_GE(solved, 150);
  EXPECT_GT(fewer, 0);  // the estimate does stop some of them earlier
}
