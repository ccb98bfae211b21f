// Statistics against published values, an independent implementation
// (scipy 1.10.1, scipy.stats.mannwhitneyu, run once by hand; the calls are
// quoted next to each number) and exact enumeration inside the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../../harness/stats.hpp"

namespace optbench::stats {
namespace {

TEST(Summary, QuartilesFollowRType7) {
  // R: quantile(c(1,2,3,4,10), c(.25,.5,.75)) = 2 3 4; mean 4, sd sqrt(12.5).
  const auto s = summarize({10, 1, 3, 2, 4});
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(12.5));
  // Interpolated: quantile(1:4, .25) = 1.75 in R.
  EXPECT_DOUBLE_EQ(quantile({4, 3, 2, 1}, 0.25), 1.75);
  EXPECT_TRUE(std::isnan(summarize({7.0}).sd));  // sd of one run is undefined (R: NA)
}

TEST(Ert, CocoDefinition) {
  // Runs: hits at 100 and 300, two failures using 1000 each:
  // ERT = (100 + 300 + 1000 + 1000) / 2 = 1200 (Hansen et al. 2009, RR-6828, sec. 2.3).
  const auto e =
      expected_running_time(1e-8, {100, std::nullopt, 300, std::nullopt}, {100, 1000, 300, 1000});
  EXPECT_EQ(e.successes, 2u);
  EXPECT_DOUBLE_EQ(e.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(e.ert, 1200.0);
  const auto none = expected_running_time(0.0, {std::nullopt}, {50});
  EXPECT_TRUE(std::isinf(none.ert));
}

TEST(Ranks, TiesGetMeanRank) {
  EXPECT_EQ(average_ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
}

// Independent reference: U of every one of the C(n1+n2, n1) splits of the
// ranks 1..N, by brute force over bit masks.
double brute_force_cdf(int n1, int n2, double u) {
  const int n = n1 + n2;
  long total = 0, below = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (__builtin_popcount(mask) != n1) continue;
    double rank_sum = 0;
    for (int r = 0; r < n; ++r)
      if (mask & (1u << r)) rank_sum += r + 1;
    ++total;
    if (rank_sum - n1 * (n1 + 1) / 2.0 <= u) ++below;
  }
  return static_cast<double>(below) / static_cast<double>(total);
}

TEST(MannWhitney, ExactDistributionMatchesEnumeration) {
  for (int n1 = 1; n1 <= 7; ++n1)
    for (int n2 = 1; n2 <= 7; ++n2)
      for (int u = 0; u <= n1 * n2; ++u)
        ASSERT_NEAR(mann_whitney_exact_cdf(n1, n2, u), brute_force_cdf(n1, n2, u), 1e-15)
            << n1 << " " << n2 << " " << u;
}

TEST(MannWhitney, PublishedCriticalValues) {
  // Two-sided alpha = 0.05 critical values of U for equal sample sizes, from
  // the standard table (e.g. Siegel & Castellan, "Nonparametric Statistics",
  // 2nd ed., 1988, Table J; Milton, JASA 59:925-934, 1964): reject iff
  // U <= c, so P(U <= c) <= 0.025 < P(U <= c + 1).
  const std::vector<std::pair<int, int>> table{{5, 2},  {6, 5},   {7, 8},
                                               {8, 13}, {10, 23}, {20, 127}};
  for (auto [n, c] : table) {
    EXPECT_LE(mann_whitney_exact_cdf(n, n, c), 0.025) << n;
    EXPECT_GT(mann_whitney_exact_cdf(n, n, c + 1), 0.025) << n;
  }
}

TEST(MannWhitney, ExactSmallSampleMatchesScipy) {
  // scipy: mannwhitneyu([1.1,2.3,3.5,4.2,5.0], [2.0,6.1,7.3,8.4,9.9,10.2],
  //        method='exact') -> statistic 4.0, pvalue 0.05194805194805195
  const auto r = mann_whitney({1.1, 2.3, 3.5, 4.2, 5.0}, {2.0, 6.1, 7.3, 8.4, 9.9, 10.2});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u, 4.0);
  EXPECT_NEAR(r.p, 0.05194805194805195, 1e-12);
  EXPECT_NEAR(r.a12, 1.0 - 4.0 / 30.0, 1e-15);  // x smaller in 26 of 30 pairs
}

TEST(MannWhitney, ExactThirtyPerSampleMatchesScipy) {
  std::vector<double> a, b;
  for (int i = 0; i < 30; ++i) {
    a.push_back(((i * 7919) % 101) / 10.0);
    b.push_back(((i * 104729) % 103) / 10.0 + 1.55);
  }
  // scipy: the same lists, method='exact' -> statistic 330.0, pvalue 0.07717875008660513;
  // method='asymptotic', use_continuity=True -> pvalue 0.0772719759293395.
  const auto r = mann_whitney(a, b);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u, 330.0);
  EXPECT_NEAR(r.p, 0.07717875008660513, 1e-12);
}

TEST(MannWhitney, TiesUseNormalApproximationWithCorrections) {
  // scipy: mannwhitneyu([1,2,2,3,3,3,4,5], [3,4,4,5,6,6,7,8,9],
  //        method='asymptotic', use_continuity=True) -> 7.0, 0.005580984136839312
  const auto r = mann_whitney({1, 2, 2, 3, 3, 3, 4, 5}, {3, 4, 4, 5, 6, 6, 7, 8, 9});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u, 7.0);
  EXPECT_NEAR(r.p, 0.005580984136839312, 1e-12);
  // By hand: n1 = 8, n2 = 9, ties 2 (x2), 3 (x4), 4 (x3), 5 (x2), 6 (x2):
  // sum t^3 - t = 6 + 60 + 24 + 6 + 6 = 102; var = 72/12 (18 - 102/272) = 105.75.
  EXPECT_NEAR(r.z, -(36.0 - 7.0 - 0.5) / std::sqrt(105.75), 1e-12);
}

TEST(MannWhitney, IdenticalSamplesGivePOne) {
  const auto r = mann_whitney({2, 2, 2, 2}, {2, 2, 2});
  EXPECT_DOUBLE_EQ(r.p, 1.0);
  EXPECT_DOUBLE_EQ(r.a12, 0.5);
  // The same sample twice: every value tied once across, U = n1 n2 / 2.
  const auto same = mann_whitney({1, 2, 3, 4}, {1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(same.p, 1.0);
  EXPECT_DOUBLE_EQ(same.a12, 0.5);
}

TEST(MannWhitney, CompleteSeparationSmallest) {
  // x all below y, n = 4, 4: exact p = 2 / C(8, 4) = 2 / 70.
  const auto r = mann_whitney({1, 2, 3, 4}, {5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_NEAR(r.p, 2.0 / 70.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.a12, 1.0);
  EXPECT_STREQ(a12_magnitude(r.a12), "large");
}

TEST(A12, VarghaDelaneyDefinitionWithTies) {
  // Pairs (x, y): x < y in 6 of 9, equal in 2 (2=2, 3=3), x > y in 1:
  // A = (6 + 2/2) / 9 for minimisation; swapped, (1 + 1) / 9.
  EXPECT_NEAR(a12_smaller_is_better({1, 2, 3}, {2, 3, 4}), 7.0 / 9.0, 1e-15);
  EXPECT_NEAR(a12_smaller_is_better({2, 3, 4}, {1, 2, 3}), 2.0 / 9.0, 1e-15);
  // The A12 reported with the Mann-Whitney test is the same quantity.
  EXPECT_NEAR(mann_whitney({1, 2, 3}, {2, 3, 4}).a12, 7.0 / 9.0, 1e-15);
  EXPECT_STREQ(a12_magnitude(0.55), "negligible");
  EXPECT_STREQ(a12_magnitude(0.60), "small");
  EXPECT_STREQ(a12_magnitude(0.68), "medium");
  EXPECT_STREQ(a12_magnitude(0.29), "large");
}

TEST(Holm, MatchesHandComputation) {
  // R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02
  // (sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 with running maximum).
  const auto q = holm_adjust({0.01, 0.04, 0.03, 0.005});
  EXPECT_NEAR(q[0], 0.03, 1e-15);
  EXPECT_NEAR(q[1], 0.06, 1e-15);
  EXPECT_NEAR(q[2], 0.06, 1e-15);
  EXPECT_NEAR(q[3], 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(holm_adjust({0.9, 0.8})[0], 1.0);  // capped at 1
}

TEST(Friedman, DemsarWorkedExample) {
  // Demšar (2006), sec. 3.2.2: 4 classifiers on 14 data sets with average
  // ranks 3.143, 2.000, 2.893, 1.964 give chi2_F = 9.28 and F_F = 3.69 with
  // (3, 39) degrees of freedom. The statistic depends only on the average
  // ranks, so any 14 rankings with rank sums 44, 28, 40.5, 27.5 reproduce it;
  // these were found by a random search (one row with a tie, as the .5 needs).
  const std::vector<std::vector<double>> ranks{
      {3, 1, 4, 2}, {2, 3, 4, 1}, {1, 4, 2, 3}, {4, 1, 2, 3},    {3, 1, 2, 4},
      {3, 2, 4, 1}, {4, 2, 3, 1}, {3, 4, 1, 2}, {3, 1, 4, 2},    {4, 1, 3, 2},
      {2, 3, 4, 1}, {4, 1, 3, 2}, {4, 1, 3, 2}, {4, 3, 1.5, 1.5}};
  const auto f = friedman(ranks);
  EXPECT_NEAR(f.average_ranks[0], 3.143, 5e-4);
  EXPECT_NEAR(f.average_ranks[1], 2.000, 5e-4);
  EXPECT_NEAR(f.average_ranks[2], 2.893, 5e-4);
  EXPECT_NEAR(f.average_ranks[3], 1.964, 5e-4);
  // Demšar's figures are without tie correction (one tied row here):
  // chi2_F = 9.28 and F_F = (N-1) chi2_F / (N(k-1) - chi2_F) = 3.69.
  EXPECT_NEAR(f.chi_square_uncorrected, 9.28, 5e-3);
  EXPECT_NEAR(13.0 * f.chi_square_uncorrected / (42.0 - f.chi_square_uncorrected), 3.69, 5e-3);
  // The reported statistic is tie-corrected, and F is computed from it.
  EXPECT_GT(f.chi_square, f.chi_square_uncorrected);
  EXPECT_NEAR(f.iman_davenport_f, 13.0 * f.chi_square / (42.0 - f.chi_square), 1e-12);
  EXPECT_DOUBLE_EQ(f.df1, 3.0);
  EXPECT_DOUBLE_EQ(f.df2, 39.0);
  // Demšar: the critical F(3, 39) at alpha 0.05 is 2.85, so p < 0.05 here;
  // and chi2 = 9.28 with 3 df gives p ~ 0.026 (chi-square table: 7.81 at 0.05, 9.35 at 0.025).
  EXPECT_LT(f.iman_davenport_p, 0.05);
  EXPECT_GT(f.chi_square_p, 0.025);
  EXPECT_LT(f.chi_square_p, 0.05);
  // Post-hoc vs the best (index 3): SE = sqrt(4 * 5 / (6 * 14)).
  EXPECT_EQ(f.best, 3u);
  const double se = std::sqrt(20.0 / 84.0);
  EXPECT_NEAR(f.z[0], (44.0 - 27.5) / 14.0 / se, 1e-12);
  EXPECT_DOUBLE_EQ(f.p[3], 1.0);
  // Holm over 3 comparisons: the smallest p is multiplied by 3.
  const double smallest = std::min({f.p[0], f.p[1], f.p[2]});
  EXPECT_NEAR(*std::min_element(f.p_holm.begin(), f.p_holm.begin() + 3),
              std::min(1.0, 3 * smallest), 1e-15);
}

TEST(Friedman, IdenticalTreatmentsGivePOne) {
  const auto f = friedman({{1, 1, 1}, {5, 5, 5}, {2, 2, 2}});
  EXPECT_DOUBLE_EQ(f.chi_square, 0.0);
  EXPECT_DOUBLE_EQ(f.chi_square_p, 1.0);
  EXPECT_DOUBLE_EQ(f.iman_davenport_p, 1.0);
}

TEST(Friedman, RejectsTooSmallTables) {
  EXPECT_THROW(friedman({{1, 2}}), std::invalid_argument);
  EXPECT_THROW(friedman({{1}, {2}}), std::invalid_argument);
}

}  // namespace
}  // namespace optbench::stats
