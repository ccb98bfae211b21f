// Frequency responses by Hessenberg reduction, loop-at-a-time classical and
// balanced disk margins (control/margins.hpp), against closed-form loops.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "../../control/margins.hpp"
#include "tests/support/third_order_lag.hpp"

namespace optbench::control {
namespace {

constexpr double rad_to_deg = 180.0 / M_PI;

TEST(Margins, HessenbergResponseMatchesADenseSolve) {
  std::mt19937_64 gen(3);
  std::normal_distribution<double> normal;
  Matrix a(20, 20), b(20, 4), c(3, 20);
  for (auto* m : {&a, &b, &c})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = normal(gen);
  const FrequencyResponse g(a, b, c);
  for (double w : {1e-3, 0.7, 5.0, 300.0}) {
    Eigen::MatrixXcd m = -a.cast<std::complex<double>>();
    m.diagonal().array() += std::complex<double>(0.0, w);
    const Eigen::MatrixXcd dense =
        c.cast<std::complex<double>>() * m.partialPivLu().solve(b.cast<std::complex<double>>());
    const Eigen::MatrixXcd fast = g(w);
    EXPECT_LT((fast - dense).norm(), 1e-10 * dense.norm()) << "w " << w;
    EXPECT_LT(std::abs(g.entry(w, 2, 1) - dense(2, 1)), 1e-10 * dense.norm());
  }
}

// l(s) = 1 / (s (s + 1)): |S - 1/2|^2 = (u^2 + 3u + 1) / (4 (u^2 - u + 1)),
// u = w^2, peaks at w = 1 with sqrt(5)/2, so alpha_max = 2/sqrt(5), the disk
// gain margins are [phi^-2, phi^2] (phi the golden ratio) and the disk phase
// margin 2 atan(1/sqrt(5)). Classical: no phase crossover, gain crossover
// at w_c^2 = (sqrt(5) - 1)/2, PM = 90 deg - atan(w_c).
void expect_integrator_lag_margins(const LoopMargins& m) {
  const double alpha = 2.0 / std::sqrt(5.0);
  const double golden = 0.5 * (1.0 + std::sqrt(5.0));
  EXPECT_NEAR(m.disk.alpha, alpha, 1e-10);
  EXPECT_NEAR(m.disk.frequency, 1.0, 1e-4);
  EXPECT_NEAR(m.disk.gain_upper, golden * golden, 1e-9);
  EXPECT_NEAR(m.disk.gain_lower, 1.0 / (golden * golden), 1e-10);
  EXPECT_NEAR(m.disk.phase_margin_deg, 2.0 * std::atan(1.0 / std::sqrt(5.0)) * rad_to_deg, 1e-8);
  const double wc = std::sqrt(0.5 * (std::sqrt(5.0) - 1.0));
  EXPECT_NEAR(m.gain_crossover, wc, 1e-9);
  EXPECT_NEAR(m.phase_margin_deg, 90.0 - std::atan(wc) * rad_to_deg, 1e-7);
  EXPECT_TRUE(std::isinf(m.gain_upper));
  EXPECT_EQ(m.gain_lower, 0.0);
}

TEST(Margins, DiskMarginOfAnIntegratorWithLagInClosedForm) {
  Matrix a(2, 2), b(2, 1), c(1, 2);
  a << 0, 1, 0, -1;
  b << 0, 1;
  c << 1, 0;
  expect_integrator_lag_margins(siso_margins(a, b, c));
  // The same loop given as a closed loop x' = (a - b c) x with the loop
  // signal u = -c x: S = 1 + (-c)(sI - a + b c)^-1 b.
  const std::vector<LoopMargins> closed = loop_at_a_time_margins(a - b * c, b, -c);
  ASSERT_EQ(closed.size(), 1u);
  expect_integrator_lag_margins(closed[0]);
  // A coarse grid that misses w = 1 still finds the peak by refinement.
  MarginGrid coarse;
  coarse.log10_lo = -2;
  coarse.log10_hi = 3;
  coarse.points = 23;
  expect_integrator_lag_margins(siso_margins(a, b, c, coarse));
}

TEST(Margins, DiskMarginOfAnUnstablePlantInClosedForm) {
  // l(s) = k / (s - 1), k = 3: |S - 1/2| peaks at w = 0 with (k + 1)/(2(k - 1)),
  // alpha = 2 (k - 1)/(k + 1) = 1: the disk gain margins [1/3, 3], of which
  // the lower one is exact (k f / (s - 1) is stable iff f > 1/3).
  Matrix a(1, 1), b(1, 1), c(1, 1);
  a << 1;
  b << 1;
  c << 3;
  MarginGrid grid;
  grid.log10_lo = -6;
  const LoopMargins m = siso_margins(a, b, c, grid);
  EXPECT_NEAR(m.disk.alpha, 1.0, 1e-9);
  EXPECT_NEAR(m.disk.gain_lower, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.disk.gain_upper, 3.0, 1e-8);
  EXPECT_NEAR(m.disk.phase_margin_deg, 2.0 * std::atan(0.5) * rad_to_deg, 1e-7);
}

TEST(Margins, ClassicalMarginsOfAThirdOrderLag) {
  // l(s) = 2 / (s + 1)^3: classical margins in closed form
  // (tests/support/third_order_lag.hpp); its disk margin against a
  // brute-force 200001-point sweep of |S - 1/2|.
  const testing::ThirdOrderLag lag;
  const LoopMargins m = siso_margins(lag.a, lag.b, lag.c);
  testing::expect_third_order_lag_margins(m);
  double peak = 0.5;
  for (int k = 0; k <= 200000; ++k) {
    const double w = std::pow(10.0, -3.0 + 5.0 * k / 200000.0);
    const std::complex<double> s1(1.0, w);
    const std::complex<double> l = 2.0 / (s1 * s1 * s1);
    peak = std::max(peak, std::abs(1.0 / (1.0 + l) - 0.5));
  }
  EXPECT_NEAR(m.disk.alpha, 1.0 / peak, 1e-8);
  // The disk is inside the classical margins.
  EXPECT_LT(m.disk.gain_upper, m.gain_upper);
  EXPECT_LT(m.disk.phase_margin_deg, m.phase_margin_deg);
}

// l(s) = num(s) / den(s) in controllable canonical form; den monic, given
// from s^0 up without its leading 1, num from s^0 up (strictly proper).
struct Companion {
  Matrix a, b, c;
  Companion(const std::vector<double>& den, const std::vector<double>& num) {
    const auto n = static_cast<Eigen::Index>(den.size());
    a = Matrix::Zero(n, n);
    b = Matrix::Zero(n, 1);
    c = Matrix::Zero(1, n);
    for (Eigen::Index i = 0; i + 1 < n; ++i) a(i, i + 1) = 1.0;
    for (Eigen::Index j = 0; j < n; ++j) a(n - 1, j) = -den[static_cast<std::size_t>(j)];
    b(n - 1, 0) = 1.0;
    for (std::size_t j = 0; j < num.size(); ++j) c(0, static_cast<Eigen::Index>(j)) = num[j];
  }
};

// Margins of l both as an open loop and as channel 0 of its closed loop
// x' = (a - b c) x (the loop-at-a-time path, S = 1 - c (sI - a + b c)^-1 b).
std::vector<LoopMargins> both_paths(const Companion& l) {
  const Matrix closed = l.a - l.b * l.c;
  EXPECT_LT(Eigen::EigenSolver<Matrix>(closed).eigenvalues().real().maxCoeff(), 0.0);
  return {siso_margins(l.a, l.b, l.c), loop_at_a_time_margins(closed, l.b, -l.c)[0]};
}

TEST(Margins, OnlyALowerGainMarginHasItsPhaseCrossover) {
  // l(s) = (s + 1)^2 / s^3: arg l = -270 + 2 atan(w) deg crosses -180 once,
  // at w = 1 where |l| = 2, so the loop is stable for gains k > 1/2 only
  // (closed loop s^3 + k s^2 + 2 k s + k, Routh: 2 k^2 > k) and never
  // meets -180 deg where |l| < 1: gain margin 1/2 (-6.02 dB) at 1 rad/s,
  // none above.
  for (const LoopMargins& m : both_paths(Companion({0, 0, 0}, {1, 2, 1}))) {
    EXPECT_NEAR(m.gain_lower, 0.5, 1e-9);
    EXPECT_TRUE(std::isinf(m.gain_upper));
    EXPECT_NEAR(m.phase_crossover, 1.0, 1e-9);
    EXPECT_NEAR(m.phase_crossover_lower, 1.0, 1e-9);
    EXPECT_EQ(m.phase_crossover_upper, 0.0);
  }
}

TEST(Margins, TheGainMarginNearestZeroDbNamesThePhaseCrossover) {
  // l(s) = 72 (s + 1)^2 / (s^3 (s + 6)^2): arg l = -270 + 2 atan(w) -
  // 2 atan(w/6) deg is -180 where tan(atan w - atan(w/6)) = 1, i.e.
  // w^2 - 5 w + 6 = 0: w = 2 with |l| = 72 * 5 / (8 * 40) = 9/8 and w = 3
  // with |l| = 72 * 10 / (27 * 45) = 16/27. Gain margins 8/9 (-1.02 dB,
  // at 2 rad/s) and 27/16 (+4.54 dB, at 3 rad/s); the lower one limits.
  for (const LoopMargins& m : both_paths(Companion({0, 0, 0, 36, 12}, {72, 144, 72}))) {
    EXPECT_NEAR(m.gain_lower, 8.0 / 9.0, 1e-9);
    EXPECT_NEAR(m.gain_upper, 27.0 / 16.0, 1e-9);
    EXPECT_NEAR(m.phase_crossover_lower, 2.0, 1e-9);
    EXPECT_NEAR(m.phase_crossover_upper, 3.0, 1e-9);
    EXPECT_NEAR(m.phase_crossover, 2.0, 1e-9);
  }
  // At gain 100 (inside the stable range 64..121.5) the upper one limits:
  // 121.5/100 is 1.69 dB, 100/64 3.88 dB.
  for (const LoopMargins& m : both_paths(Companion({0, 0, 0, 36, 12}, {100, 200, 100})))
    EXPECT_NEAR(m.phase_crossover, 3.0, 1e-9);
}

TEST(Margins, BalancedDiskConversions) {
  // 6 dB (factor 10^(6/20)) both ways is alpha = 2 (g - 1)/(g + 1) = 0.6646
  // (MATLAB gm2dm's documented example), with 2 atan(alpha/2) = 36.76 deg.
  const double g = std::pow(10.0, 6.0 / 20.0);
  const DiskMargin d = balanced_disk(2.0 * (g - 1.0) / (g + 1.0));
  EXPECT_NEAR(d.alpha, 0.6646, 1e-4);
  EXPECT_NEAR(d.gain_upper, g, 1e-12);
  EXPECT_NEAR(d.gain_lower, 1.0 / g, 1e-12);
  EXPECT_NEAR(d.phase_margin_deg, 36.76, 0.01);
  const DiskMargin big = balanced_disk(2.5);
  EXPECT_TRUE(std::isinf(big.gain_upper));
  EXPECT_EQ(big.gain_lower, 0.0);
  EXPECT_EQ(big.phase_margin_deg, 90.0);
}

TEST(Margins, BadSizesAreConfigErrors) {
  EXPECT_THROW((void)FrequencyResponse(Matrix::Zero(2, 3), Matrix::Zero(2, 1), Matrix::Zero(1, 2)),
               ConfigError);
  EXPECT_THROW(
      (void)loop_at_a_time_margins(Matrix::Zero(2, 2), Matrix::Zero(2, 2), Matrix::Zero(1, 2)),
      ConfigError);
  MarginGrid bad;
  bad.points = 1;
  EXPECT_THROW(
      (void)siso_margins(-Matrix::Identity(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1), bad),
      ConfigError);
}

}  // namespace
}  // namespace optbench::control
