// The run-time dispatched kernels (control/dispatch.hpp) and small_gemm.hpp:
// every kernel set this processor runs against scalar references written
// with std::fma in the documented order (bit for bit), and against Eigen
// (to rounding).
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "../../control/dispatch.hpp"
#include "../../control/kernels.hpp"
#include "../../control/small_gemm.hpp"
#include "../../core/rng.hpp"

namespace {
namespace ck = optbench::control::kernels;

// The vector sets this processor runs (none on a processor without AVX2 + FMA).
std::vector<ck::KernelSet> vector_sets() {
  std::vector<ck::KernelSet> sets;
  for (const auto set : {ck::KernelSet::avx2_fma, ck::KernelSet::avx512})
    if (ck::processor_runs(set)) sets.push_back(set);
  return sets;
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

std::vector<double> random_values(optbench::Rng& rng, long count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (auto& x : v) x = rng.normal();
  return v;
}

TEST(KernelDispatch, ChoosesTheWidestSetTheProcessorRuns) {
  const ck::KernelSet chosen = ck::processor_kernels();
  EXPECT_TRUE(ck::processor_runs(chosen));
  EXPECT_TRUE(ck::processor_runs(ck::KernelSet::portable));
  if (chosen != ck::KernelSet::avx512) {
    EXPECT_FALSE(ck::processor_runs(ck::KernelSet::avx512));
  }
  if (chosen == ck::KernelSet::portable) {
    EXPECT_FALSE(ck::processor_runs(ck::KernelSet::avx2_fma));
  }
  EXPECT_EQ(ck::processor_kernels(), chosen);  // decided once
  EXPECT_STREQ(ck::kernel_set_name(ck::KernelSet::avx512), "avx512f");
  EXPECT_STREQ(ck::kernel_set_name(ck::KernelSet::avx2_fma), "avx2+fma");
  EXPECT_STREQ(ck::kernel_set_name(ck::KernelSet::portable), "portable");
}

TEST(KernelDispatch, PortableSetRefusesAndTouchesNothing) {
  double a[4] = {1, 2, 3, 4}, c[4] = {7, 7, 7, 7};
  EXPECT_FALSE(ck::small_gemm_with(ck::KernelSet::portable, 2, 2, 2, a, 2, a, 2, c, 2));
  EXPECT_FALSE(ck::gram_with(ck::KernelSet::portable, 2, 2, a, 2, c, 2));
  for (double x : c) EXPECT_EQ(x, 7.0);
  double largest[2];
  EXPECT_EQ(ck::gauss_jordan_padded_with(ck::KernelSet::portable, a, 8, 2, largest),
            ck::Dispatched::unavailable);
}

// C = A B, each element fma(a_ip, b_pj, acc) over p in order from zero.
TEST(SmallGemm, EveryKernelIsTheOrderedFmaChainBitForBit) {
  optbench::Rng rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + static_cast<int>(rng.uniform() * 50);
    const int depth = 1 + static_cast<int>(rng.uniform() * 40);
    const int cols = 1 + static_cast<int>(rng.uniform() * 9);
    const long lda = rows + (trial % 3), ldb = depth + (trial % 2), ldc = rows + 2;
    const auto a = random_values(rng, lda * depth);
    const auto b = random_values(rng, ldb * cols);
    std::vector<double> expected(static_cast<std::size_t>(ldc * cols), -1.0);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) {
        double acc = 0.0;
        for (int p = 0; p < depth; ++p) acc = std::fma(a[p * lda + i], b[j * ldb + p], acc);
        expected[j * ldc + i] = acc;
      }
    for (const auto set : vector_sets()) {
      std::vector<double> c(expected.size(), -1.0);  // the padding rows must stay -1
      ASSERT_TRUE(
          ck::small_gemm_with(set, rows, depth, cols, a.data(), lda, b.data(), ldb, c.data(), ldc));
      for (std::size_t k = 0; k < c.size(); ++k)
        ASSERT_TRUE(same_bits(c[k], expected[k])) << ck::kernel_set_name(set) << " " << rows << "x"
                                                  << depth << "x" << cols << " at " << k;
    }
    std::vector<double> c(expected.size(), -1.0);
    if (ck::small_gemm(rows, depth, cols, a.data(), lda, b.data(), ldb, c.data(), ldc)) {
      for (std::size_t k = 0; k < c.size(); ++k) ASSERT_TRUE(same_bits(c[k], expected[k]));
    }
  }
}

TEST(SmallGemm, BuildKernelRunsWhereTheProcessorHasOne) {
  // Inline in AVX-512 builds; elsewhere exactly when a vector set exists.
  double a[1] = {2.0}, b[1] = {3.0}, c[1] = {0.0};
  const bool done = ck::small_gemm(1, 1, 1, a, 1, b, 1, c, 1);
  EXPECT_EQ(done, ck::small_gemm_inline || ck::processor_kernels() != ck::KernelSet::portable);
  if (done) {
    EXPECT_EQ(c[0], 6.0);
  }
}

// G = A'A: per dot product two 8-lane accumulators over alternate 8-row
// chunks (pairs (0,1), (2,3), ... while a pair ends before the last chunk;
// the rest into the first), zero-padded past depth, then
// ((l0+l1)+(l2+l3))+((l4+l5)+(l6+l7)) of their sum.
double gram_reference(const double* x, const double* y, int depth) {
  const int chunks = (depth + 7) / 8;
  const int paired = 2 * ((chunks - 1) / 2);
  double even[8] = {}, odd[8] = {};
  for (int c = 0; c < chunks; ++c)
    for (int l = 0; l < 8; ++l) {
      const int r = 8 * c + l;
      const double xr = r < depth ? x[r] : 0.0, yr = r < depth ? y[r] : 0.0;
      double& acc = (c < paired && c % 2 == 1) ? odd[l] : even[l];
      acc = std::fma(xr, yr, acc);
    }
  double s[8];
  for (int l = 0; l < 8; ++l) s[l] = even[l] + odd[l];
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

TEST(Gram, EveryKernelIsTheDocumentedOrderBitForBit) {
  optbench::Rng rng(32);
  for (int trial = 0; trial < 120; ++trial) {
    const int depth = 1 + static_cast<int>(rng.uniform() * 170);
    const int n = 1 + static_cast<int>(rng.uniform() * 22);
    const long lda = depth + (trial % 3), ldg = n + 1;
    const auto a = random_values(rng, lda * n);
    Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> am(a.data(), depth, n,
                                                                  Eigen::OuterStride<>(lda));
    const Eigen::MatrixXd eigen_gram = am.transpose() * am;
    for (const auto set : vector_sets()) {
      std::vector<double> g(static_cast<std::size_t>(ldg * n), -1.0);
      ASSERT_TRUE(ck::gram_with(set, depth, n, a.data(), lda, g.data(), ldg));
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double expected = gram_reference(a.data() + std::min(i, j) * lda,
                                                 a.data() + std::max(i, j) * lda, depth);
          ASSERT_TRUE(same_bits(g[j * ldg + i], expected))
              << ck::kernel_set_name(set) << " depth " << depth << " n " << n << " (" << i << ","
              << j << ")";
          EXPECT_NEAR(g[j * ldg + i], eigen_gram(i, j), 1e-13 * depth * (1.0 + eigen_gram.norm()));
        }
        EXPECT_EQ(g[j * ldg + n], -1.0);  // padding untouched
      }
    }
  }
}

// kernels.hpp's padded Gauss-Jordan, with each column update fma(-s, c, a).
bool gauss_jordan_reference(std::vector<double>& a, int rows, int n, std::vector<double>& largest) {
  std::vector<int> swapped(static_cast<std::size_t>(n));
  std::vector<double> pivot_row(static_cast<std::size_t>(n)),
      column(static_cast<std::size_t>(rows));
  auto at = [&](int i, int j) -> double& { return a[static_cast<std::size_t>(j * rows + i)]; };
  for (int k = 0; k < n; ++k) {
    int p = k;
    double big = std::abs(at(k, k));
    for (int i = k + 1; i < n; ++i)
      if (std::abs(at(i, k)) > big) {
        big = std::abs(at(i, k));
        p = i;
      }
    if (!(big > 0.0) || !std::isfinite(big)) return false;
    if (p != k)
      for (int j = 0; j < n; ++j) std::swap(at(k, j), at(p, j));
    swapped[k] = p;
    largest[k] = big;
    const double pivot = at(k, k);
    at(k, k) = 1.0;
    for (int j = 0; j < n; ++j) pivot_row[j] = at(k, j) / pivot;
    for (int i = 0; i < rows; ++i) column[i] = at(i, k);
    column[k] = 0.0;
    for (int i = 0; i < rows; ++i) at(i, k) = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < rows; ++i) at(i, j) = std::fma(-pivot_row[j], column[i], at(i, j));
    for (int j = 0; j < n; ++j) at(k, j) = pivot_row[j];
  }
  for (int k = n - 1; k >= 0; --k)
    if (swapped[k] != k)
      for (int i = 0; i < rows; ++i) std::swap(at(i, k), at(i, swapped[k]));
  return true;
}

TEST(GaussJordanDispatched, EveryKernelIsTheFusedEliminationBitForBit) {
  optbench::Rng rng(33);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 8 * (1 + trial % 4);
    const int n = 1 + static_cast<int>(rng.uniform() * rows);
    std::vector<double> a(static_cast<std::size_t>(rows * n), 0.0);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        a[j * rows + i] = rng.normal() * std::pow(10.0, (i + trial) % 7 - 3);
    std::vector<double> expected = a, largest_expected(static_cast<std::size_t>(n));
    ASSERT_TRUE(gauss_jordan_reference(expected, rows, n, largest_expected));
    for (const auto set : vector_sets()) {
      std::vector<double> got = a, largest(static_cast<std::size_t>(n));
      ASSERT_EQ(ck::gauss_jordan_padded_with(set, got.data(), rows, n, largest.data()),
                ck::Dispatched::done);
      for (std::size_t k = 0; k < got.size(); ++k)
        ASSERT_TRUE(same_bits(got[k], expected[k]))
            << ck::kernel_set_name(set) << " " << rows << "x" << n << " at " << k;
      for (int k = 0; k < n; ++k) EXPECT_TRUE(same_bits(largest[k], largest_expected[k]));
      // And it is the inverse.
      Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> am(a.data(), n, n,
                                                                    Eigen::OuterStride<>(rows));
      Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> inv(got.data(), n, n,
                                                                     Eigen::OuterStride<>(rows));
      const double residual =
          (Eigen::MatrixXd(am) * Eigen::MatrixXd(inv) - Eigen::MatrixXd::Identity(n, n)).norm() /
          (am.norm() * inv.norm());
      EXPECT_LT(residual, 1e-13);
      for (int j = 0; j < n; ++j)
        for (int i = n; i < rows; ++i) EXPECT_EQ(got[j * rows + i], 0.0);  // padding stays zero
    }
  }
}

TEST(GaussJordanDispatched, SingularNonFiniteAndUnsupportedShapes) {
  for (const auto set : vector_sets()) {
    double largest[3];
    std::vector<double> rank2 = {1, 2, 0, 0, 0, 0, 0, 0, 2, 4, 1, 0,
                                 0, 0, 0, 0, 3, 6, 1, 0, 0, 0, 0, 0};
    EXPECT_EQ(ck::gauss_jordan_padded_with(set, rank2.data(), 8, 3, largest),
              ck::Dispatched::refused);
    std::vector<double> nan(24, 0.0);
    nan[0] = 1.0;
    nan[9] = std::numeric_limits<double>::quiet_NaN();
    nan[18] = 1.0;
    EXPECT_EQ(ck::gauss_jordan_padded_with(set, nan.data(), 8, 3, largest),
              ck::Dispatched::refused);
    std::vector<double> inf(24, 0.0);
    inf[0] = std::numeric_limits<double>::infinity();
    inf[9] = inf[18] = 1.0;
    EXPECT_EQ(ck::gauss_jordan_padded_with(set, inf.data(), 8, 3, largest),
              ck::Dispatched::refused);
    std::vector<double> odd_rows(30, 0.0);
    EXPECT_EQ(ck::gauss_jordan_padded_with(set, odd_rows.data(), 10, 3, largest),
              ck::Dispatched::unavailable);
  }
}

// The fixed-size templates the fitness calls give the same answers through
// whichever path this build and processor take.
TEST(GaussJordanDispatched, PaddedTemplateAgreesWithTheDynamicInverse) {
  optbench::Rng rng(34);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 22, 22> a;
    for (int j = 0; j < 22; ++j)
      for (int i = 0; i < 22; ++i) a(i, j) = rng.normal();
    Eigen::Matrix<double, 24, 22> padded = Eigen::Matrix<double, 24, 22>::Zero();
    padded.topRows<22>() = a;
    double log_det = 0.0;
    ASSERT_TRUE((ck::gauss_jordan_inverse_padded<24, 22>(padded, log_det)));
    Eigen::MatrixXd dynamic = a;
    double log_det_dynamic = 0.0;
    ASSERT_TRUE(ck::gauss_jordan_inverse<Eigen::Dynamic>(dynamic, log_det_dynamic));
    EXPECT_LT((padded.topRows<22>() - dynamic).norm(), 1e-12 * dynamic.norm());
    EXPECT_NEAR(log_det, log_det_dynamic, 1e-12 * std::max(1.0, std::abs(log_det_dynamic)));
    EXPECT_TRUE(padded.bottomRows<2>().isZero(0.0));
  }
}

}  // namespace
