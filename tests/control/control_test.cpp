// The control toolkit against closed-form solutions and residuals.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "../../control/control.hpp"
#include "../../core/rng.hpp"

namespace {
using optbench::control::Matrix;
namespace control = optbench::control;

Matrix mat(std::initializer_list<std::initializer_list<double>> rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (double v : row) m(i, j++) = v;
    ++i;
  }
  return m;
}

TEST(Care, ScalarClosedForm) {
  // 2 a P - P^2 b^2 / r + q = 0  =>  P = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
  for (const double a : {-3.0, 0.0, 0.5, 4.0}) {
    const double b = 2.0, q = 3.0, r = 0.7;
    const auto s = control::solve_care(mat({{a}}), mat({{b}}), mat({{q}}), mat({{r}}));
    const double expected = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    EXPECT_NEAR(s.P(0, 0), expected, 1e-12 * std::abs(expected)) << "a = " << a;
    EXPECT_LT(s.relative_residual, 1e-14);
    EXPECT_LT(s.closed_loop_max_real, 0.0);
  }
}

TEST(Care, DoubleIntegratorKnownP) {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: P = [sqrt3 1; 1 sqrt3].
  const auto s = control::solve_care(mat({{0, 1}, {0, 0}}), mat({{0}, {1}}), Matrix::Identity(2, 2),
                                     mat({{1}}));
  const double r3 = std::sqrt(3.0);
  EXPECT_LT((s.P - mat({{r3, 1}, {1, r3}})).norm(), 1e-13);
  EXPECT_LT(s.relative_residual, 1e-14);
}

TEST(Lqr, TripleIntegratorButterworthGains) {
  // Chain x1' = x2, x2' = x3, x3' = u with Q = diag(q, 0, 0), R = r: the
  // optimal closed loop has the third-order Butterworth poles of radius
  // w = (q/r)^(1/6), i.e. s^3 + 2w s^2 + 2w^2 s + w^3, so K = [w^3 2w^2 2w].
  for (const double ratio : {1e-6, 1e-2, 1.0, 1e3, 1e6}) {
    const double r = 0.3;
    const Matrix a = mat({{0, 1, 0}, {0, 0, 1}, {0, 0, 0}});
    const Matrix b = mat({{0}, {0}, {1}});
    Matrix q = Matrix::Zero(3, 3);
    q(0, 0) = ratio * r;
    const auto reg = control::lqr(a, b, q, mat({{r}}));
    const double w = std::pow(ratio, 1.0 / 6.0);
    const Eigen::RowVector3d expected(w * w * w, 2 * w * w, 2 * w);
    EXPECT_LT((reg.K - expected).norm(), 1e-10 * expected.norm()) << "q/r = " << ratio;
    EXPECT_LT(reg.riccati.relative_residual, 1e-12);
  }
}

TEST(Care, RandomSystemsResidualAtRoundingLevel) {
  optbench::Rng rng(42);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 9;
    const int m = 1 + trial % 3;
    Matrix a(n, n), b(n, m), c(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = rng.uniform(-2.0, 2.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) b(i, j) = rng.uniform(-1.0, 1.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) c(i, j) = rng.uniform(-1.0, 1.0);
    const Matrix q = c.transpose() * c + 1e-3 * Matrix::Identity(n, n);
    const Matrix r = Matrix::Identity(m, m) * rng.uniform(0.1, 10.0);
    const auto s = control::solve_care(a, b, q, r);
    EXPECT_LT(s.relative_residual, 1e-12) << "trial " << trial;
    // Recomputed independently (G formed differently): the same rounding level.
    EXPECT_LT(control::care_relative_residual(a, b, q, r, s.P), 1e-12);
    EXPECT_LT((s.P - s.P.transpose()).norm(), 1e-12 * s.P.norm());
    EXPECT_TRUE(control::is_hurwitz(a - b * r.inverse() * b.transpose() * s.P));
  }
}

TEST(Care, FailsLoudlyWithoutStabilisingSolution) {
  // Unstable mode the input cannot reach.
  EXPECT_THROW(control::solve_care(mat({{1, 0}, {0, -1}}), mat({{0}, {1}}), Matrix::Identity(2, 2),
                                   mat({{1}})),
               control::RiccatiError);
  // Undamped oscillator, no input, Q = 0: Hamiltonian eigenvalues +-i on the axis.
  try {
    control::solve_care(mat({{0, 1}, {-1, 0}}), mat({{0}, {0}}), Matrix::Zero(2, 2), mat({{1}}));
    ADD_FAILURE() << "expected RiccatiError";
  } catch (const optbench::NumericalError& e) {
    EXPECT_NE(dynamic_cast<const control::RiccatiError*>(&e), nullptr) << e.what();
  }
  // R not positive definite.
  EXPECT_THROW(control::solve_care(mat({{-1}}), mat({{1}}), mat({{1}}), mat({{-1}})),
               control::RiccatiError);
}

TEST(Kalman, ScalarDualClosedForm) {
  // a P + P a - P^2 c^2 / rn + g^2 qn = 0.
  const double a = 0.8, c = 1.5, g = 2.0, qn = 0.4, rn = 0.2;
  const auto est =
      control::kalman_gain(mat({{a}}), mat({{c}}), mat({{g}}), mat({{qn}}), mat({{rn}}));
  const double p = rn * (a + std::sqrt(a * a + c * c * g * g * qn / rn)) / (c * c);
  EXPECT_NEAR(est.riccati.P(0, 0), p, 1e-12 * p);
  EXPECT_NEAR(est.L(0, 0), p * c / rn, 1e-12 * p * c / rn);
}

TEST(Expm, RotationAndScaling) {
  for (const double t : {1e-3, 0.1, 0.9, 2.0, 5.0, 50.0}) {
    const Matrix e = control::expm(mat({{0, t}, {-t, 0}}));
    EXPECT_LT((e - mat({{std::cos(t), std::sin(t)}, {-std::sin(t), std::cos(t)}})).norm(), 1e-13)
        << "t = " << t;
  }
  // Non-normal: exp([a b; 0 a]) = e^a [1 b; 0 1].
  const Matrix e = control::expm(mat({{-2, 30}, {0, -2}}));
  EXPECT_LT((e - std::exp(-2.0) * mat({{1, 30}, {0, 1}})).norm(), 1e-12 * 30 * std::exp(-2.0));
}

TEST(Zoh, ScalarAndDoubleIntegrator) {
  const double a = -3.0, b = 2.0, dt = 0.01;
  const auto d = control::c2d_zoh(mat({{a}}), mat({{b}}), dt);
  EXPECT_NEAR(d.Phi(0, 0), std::exp(a * dt), 1e-15);
  EXPECT_NEAR(d.Gamma(0, 0), (std::exp(a * dt) - 1.0) / a * b, 1e-15);
  const auto di = control::c2d_zoh(mat({{0, 1}, {0, 0}}), mat({{0}, {1}}), 0.5);
  EXPECT_LT((di.Phi - mat({{1, 0.5}, {0, 1}})).norm(), 1e-15);
  EXPECT_LT((di.Gamma - mat({{0.125}, {0.5}})).norm(), 1e-15);
}

TEST(Lyapunov, ResidualOnRandomStableMatrix) {
  optbench::Rng rng(7);
  Matrix a(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = rng.uniform(-1.0, 1.0);
  a.diagonal().array() -= 4.0;
  const Matrix w = Matrix::Identity(6, 6);
  const Matrix x = control::solve_lyapunov(a, w);
  EXPECT_LT((a.transpose() * x + x * a + w).norm(), 1e-13 * x.norm());
}

TEST(Lyapunov, ComplexPairsAndNonSymmetricWeight) {
  // Lightly damped pairs (the 2x2 blocks of the real Schur form), a real
  // pole, and a W that is not symmetric: the residual of the symmetric part
  // of the equation (the solver returns the symmetric X of (W + W')/2).
  Matrix a = Matrix::Zero(7, 7);
  a.block(0, 0, 2, 2) = mat({{-0.01, 3.0}, {-3.0, -0.01}});
  a.block(2, 2, 2, 2) = mat({{-0.5, 40.0}, {-0.2, -0.5}});
  a.block(4, 4, 2, 2) = mat({{-2.0, 1.0}, {-1.0, -2.0}});
  a(6, 6) = -7.0;
  optbench::Rng rng(11);
  Matrix mix(7, 7), w(7, 7);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      mix(i, j) = rng.uniform(-1.0, 1.0) + (i == j ? 2.0 : 0.0);
      w(i, j) = rng.uniform(-1.0, 1.0);
    }
  a = mix * a * mix.inverse();  // the same spectrum, no longer block diagonal
  const Matrix x = control::solve_lyapunov(a, w);
  const Matrix w_sym = 0.5 * (w + w.transpose());
  EXPECT_LT((a.transpose() * x + x * a + w_sym).norm(), 1e-11 * x.norm());
  EXPECT_EQ((x - x.transpose()).norm(), 0.0);
}

TEST(Lyapunov, SingularEquationIsANumericalError) {
  // Eigenvalues +-2i: lambda + conj(lambda) = 0, so A'X + XA is singular.
  EXPECT_THROW(control::solve_lyapunov(mat({{0.0, 2.0}, {-2.0, 0.0}}), Matrix::Identity(2, 2)),
               optbench::NumericalError);
  // A zero eigenvalue beside a stable one.
  EXPECT_THROW(control::solve_lyapunov(mat({{0.0, 1.0}, {0.0, -1.0}}), Matrix::Identity(2, 2)),
               optbench::NumericalError);
}

TEST(Sigma, MatchesTheComplexSvdOfTheFrequencyResponse) {
  // Two inputs, three outputs, a lightly damped pair: the singular values
  // from the real form agree with those of G(jw) computed by hand from
  // the eigenvalues of G^H G (2x2, closed form).
  const Matrix a = mat({{-0.1, 5.0, 0.0}, {-5.0, -0.1, 1.0}, {0.0, 0.0, -2.0}});
  const Matrix b = mat({{1.0, 0.0}, {0.0, 1.0}, {1.0, -1.0}});
  const Matrix c = mat({{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.0, 1.0, 1.0}});
  control::StateSpace s{a, b, c, mat({{0.0, 0.1}, {0.0, 0.0}, {0.2, 0.0}})};
  const auto omegas = control::logspace(-1, 2, 7);
  const Matrix sv = control::singular_values(s, omegas);
  ASSERT_EQ(sv.rows(), 2);
  for (Eigen::Index k = 0; k < omegas.size(); ++k) {
    const Eigen::MatrixXcd g = control::frequency_response(s, omegas(k));
    const Eigen::Matrix2cd h = g.adjoint() * g;  // Hermitian, eigenvalues sigma^2
    const double mean = 0.5 * (h(0, 0).real() + h(1, 1).real());
    const double half_gap =
        std::sqrt(0.25 * std::pow(h(0, 0).real() - h(1, 1).real(), 2) + std::norm(h(0, 1)));
    EXPECT_NEAR(sv(0, k), std::sqrt(mean + half_gap), 1e-12 * sv(0, k));
    EXPECT_NEAR(sv(1, k), std::sqrt(mean - half_gap), 1e-9 * sv(0, k));
  }
}

TEST(FrequencyResponse, ResolventSolvesTheComplexSystem) {
  const Matrix a = mat({{-0.1, 5.0, 0.0}, {-5.0, -0.1, 1.0}, {0.0, 0.0, -2.0}});
  const Matrix b = mat({{1.0}, {0.0}, {2.0}});
  const Matrix c = mat({{0.0, 1.0, 1.0}});
  control::StateSpace s{a, b, c, mat({{0.5}})};
  for (const double omega : {0.0, 0.3, 4.9, 50.0}) {
    const Eigen::MatrixXcd g = control::frequency_response(s, omega);
    Eigen::MatrixXcd resolvent = -a.cast<std::complex<double>>();
    resolvent.diagonal().array() += std::complex<double>(0.0, omega);
    const Eigen::MatrixXcd x = resolvent.fullPivLu().solve(b.cast<std::complex<double>>());
    const std::complex<double> expected = (c.cast<std::complex<double>>() * x)(0, 0) + 0.5;
    EXPECT_LT(std::abs(g(0, 0) - expected), 1e-13 * std::abs(expected)) << "omega " << omega;
  }
}

TEST(Stability, EigenvalueChecks) {
  EXPECT_TRUE(control::is_hurwitz(mat({{-1, 5}, {0, -2}})));
  EXPECT_FALSE(control::is_hurwitz(mat({{0, 1}, {-1, 0}})));
  EXPECT_NEAR(control::max_real_eigenvalue(mat({{0.5, 1}, {-1, 0.5}})), 0.5, 1e-14);
  EXPECT_FALSE(control::is_hurwitz(mat({{-1e-7}}), 1e-6));
}

TEST(Sigma, FirstOrderLagAndDiagonal) {
  // G(s) = diag(1/(s+1), 10/(s+10)).
  control::StateSpace s{mat({{-1, 0}, {0, -10}}), mat({{1, 0}, {0, 10}}), Matrix::Identity(2, 2),
                        Matrix::Zero(2, 2)};
  const auto omegas = control::logspace(-2, 3, 11);
  EXPECT_NEAR(omegas(0), 1e-2, 1e-17);
  EXPECT_NEAR(omegas(10), 1e3, 1e-10);
  const Matrix sv = control::singular_values(s, omegas);
  for (Eigen::Index k = 0; k < omegas.size(); ++k) {
    const double w = omegas(k);
    const double g1 = 1.0 / std::hypot(1.0, w), g2 = 10.0 / std::hypot(10.0, w);
    EXPECT_NEAR(sv(0, k), std::max(g1, g2), 1e-13);
    EXPECT_NEAR(sv(1, k), std::min(g1, g2), 1e-13);
  }
}

TEST(Series, ComposesTransferFunctions) {
  // 1/(s+1) then 2/(s+3): 2/((s+1)(s+3)).
  control::StateSpace g1{mat({{-1}}), mat({{1}}), mat({{1}}), mat({{0}})};
  control::StateSpace g2{mat({{-3}}), mat({{1}}), mat({{2}}), mat({{0}})};
  const auto s = control::series(g1, g2);
  const std::complex<double> jw(0.0, 2.0);
  EXPECT_LT(std::abs(control::frequency_response(s, 2.0)(0, 0) - 2.0 / ((jw + 1.0) * (jw + 3.0))),
            1e-14);
}

}  // namespace
