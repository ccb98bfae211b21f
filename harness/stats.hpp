#pragma once
// Statistics for comparing optimisers from a results directory. Everything
// here is minimisation: smaller values are better.
//
// References:
//  - Mann & Whitney, Ann. Math. Statist. 18(1):50-60, 1947 (rank-sum test);
//    normal approximation with tie correction as in Conover, "Practical
//    Nonparametric Statistics", 3rd ed., 1999, sec. 5.1.
//  - Vargha & Delaney, J. Educ. Behav. Statist. 25(2):101-132, 2000 (A12).
//  - Holm, Scand. J. Statist. 6(2):65-70, 1979 (step-down correction).
//  - Friedman, J. Amer. Statist. Assoc. 32:675-701, 1937; Iman & Davenport,
//    Commun. Statist. A9(6):571-595, 1980 (F form); Demšar, JMLR 7:1-30,
//    2006, sec. 3.2.2 (formulas, post-hoc z against a control);
//    Derrac, García, Molina & Herrera, Swarm Evol. Comput. 1(1):3-18, 2011
//    (their use for metaheuristics).
//  - COCO: Hansen, Auger, Ros, Mersmann, Tušar & Brockhoff, "COCO: a platform
//    for comparing continuous optimizers in a black-box setting", Optim.
//    Methods Softw. 36(1):114-144, 2021; Hansen et al., "Real-parameter
//    black-box optimization benchmarking 2009: experimental setup", INRIA
//    RR-6828 (ERT).
// p-values come from Boost.Math distributions (normal, chi_squared, fisher_f).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace optbench::stats {

struct Summary {
  std::size_t n = 0;
  double median = 0, q1 = 0, q3 = 0, mean = 0, sd = 0, min = 0, max = 0;
};
// Quartiles by linear interpolation between order statistics (Hyndman & Fan
// 1996 definition 7, R's default); sd with n - 1 (NaN when n == 1: undefined,
// as R's sd() of one value).
Summary summarize(std::vector<double> values);
double quantile(std::vector<double> values, double probability);

// Expected running time to a target (COCO): the evaluations of all runs, a
// successful run counting its evaluations up to the first hit and an
// unsuccessful one all it used, divided by the number of successes.
// Infinite when no run succeeded.
struct TargetOutcome {
  double target = 0;
  std::size_t runs = 0;
  std::size_t successes = 0;
  double success_rate = 0;
  double ert = 0;
};
// hits[i]: first evaluation at which run i reached the target (nullopt: never);
// used[i]: evaluations run i used.
TargetOutcome expected_running_time(double target,
                                    const std::vector<std::optional<std::int64_t>>& hits,
                                    const std::vector<std::int64_t>& used);

// Average ranks of `values` (1 = smallest), ties get the mean of their ranks.
std::vector<double> average_ranks(const std::vector<double>& values);

struct MannWhitney {
  double u = 0;  // U of the first sample: #(x > y) + 0.5 #(x == y)
  double z = 0;  // normal score (0 for the exact test)
  double p = 1;  // two-sided
  bool exact = false;
  double a12 = 0.5;  // P(x < y) + 0.5 P(x == y): chance that x beats y
};
// Exact null distribution (counted, no ties, both samples <= exact_limit),
// otherwise normal approximation with tie and continuity correction.
inline constexpr std::size_t mann_whitney_exact_limit = 30;
MannWhitney mann_whitney(const std::vector<double>& x, const std::vector<double>& y);
// Exact P(U <= u) under H0 for sample sizes n1, n2 (no ties).
double mann_whitney_exact_cdf(std::size_t n1, std::size_t n2, double u);

// Vargha-Delaney A for minimisation: P(x < y) + 0.5 P(x == y).
double a12_smaller_is_better(const std::vector<double>& x, const std::vector<double>& y);
// Vargha & Delaney (2000) magnitude labels on |A - 0.5|: negligible < 0.06
// <= small < 0.14 <= medium < 0.21 <= large.
const char* a12_magnitude(double a12);

// Holm-adjusted p-values, same order as the input.
std::vector<double> holm_adjust(const std::vector<double>& p);

struct Friedman {
  std::size_t blocks = 0;             // N (problems)
  std::size_t treatments = 0;         // k (optimisers)
  std::vector<double> average_ranks;  // per treatment, 1 = best
  // Tie-corrected as scipy.stats.friedmanchisquare and R's friedman.test:
  // chi2 = chi2_uncorrected / C, C = 1 - sum over blocks and tie groups of
  // (t^3 - t) / (N k (k^2 - 1)) (Conover 1999, sec. 5.8; C = 1 without ties).
  double chi_square = 0, chi_square_p = 1;
  double chi_square_uncorrected = 0, tie_correction = 1;
  double iman_davenport_f = 0, iman_davenport_p = 1;
  double df1 = 0, df2 = 0;
  // Post-hoc against the best-ranked treatment (Demšar 2006, sec. 3.2.2):
  // z = (R_i - R_best) / sqrt(k (k + 1) / (6 N)), two-sided normal p, Holm.
  std::size_t best = 0;
  std::vector<double> z, p, p_holm;  // per treatment; best's own entries are 0, 1, 1
  // Non-empty when there are too few blocks for the chi-square approximation
  // to mean much (Demšar 2006, sec. 3.2.2: rule of thumb N > 10).
  std::string warning;
};
// rows = blocks (problems), columns = treatments (optimisers), smaller better.
// Needs N >= 2 and k >= 2.
Friedman friedman(const std::vector<std::vector<double>>& table);

}  // namespace optbench::stats
