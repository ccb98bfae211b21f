// The success-history and self-adaptive differential evolutions (lshade,
// jade, jde) and the de strategies: convergence on Rastrigin-30 at a stated
// budget and precision (their 10-D sphere claims are in optimizers_test.cpp),
// the box (also with the optimum on a corner of the box), L-SHADE's
// population size reduction, jde's optional halving, the shared pieces of
// optimizers/de/pbest.hpp (binomial crossover, partial rankings, tan) and
// determinism across thread counts. The
// precisions are what the algorithms reach at these budgets, with a margin of
// several orders of magnitude (measured medians in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/optimizer.hpp"
#include "../../optimizers/common.hpp"
#include "../../optimizers/de/pbest.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"
#include "tests/support/checked_run.hpp"

namespace optbench {
namespace {

using testing::best_after;
using testing::checked_run;
using testing::LoggedRun;

// Sum of squares centred beyond the upper corner of [-5, 5]^d: the optimum of
// the box is its upper corner (5, ..., 5), value d * 4, so the search lives on
// the boundary and the bound repair is exercised on every generation.
class CornerSphere final : public Problem {
 public:
  explicit CornerSphere(Eigen::Index d) : d_(d) {}
  [[nodiscard]] std::string name() const override { return "corner-sphere"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(d_, -5.0), Vector::Constant(d_, 5.0)};
  }
  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    return (x.array() - 7.0).square().sum();
  }
  [[nodiscard]] double box_optimum() const { return 4.0 * static_cast<double>(d_); }

 private:
  Eigen::Index d_;
};

}  // namespace

// Rastrigin-30 at 200,000 evaluations: measured medians lshade 1e-11, jade 0,
// jde 0 (pagmo2's de rand/1/exp at population 20: 0).
TEST(DeFamily, AdaptiveDesSolveRastrigin30) {
  for (const std::string name : {"lshade", "jade", "jde"})
    for (std::uint64_t seed : {1, 2, 3})
      EXPECT_LT(best_after(name, {}, "rastrigin", 30, 200000, seed), 1e-6)
          << name << " seed " << seed;
}

TEST(DeFamily, OptimumOnTheBoundaryIsReachedFromInside) {
  const CornerSphere problem(8);
  for (const std::string name : {"lshade", "jade", "jde", "de"}) {
    for (std::uint64_t seed : {1, 2}) {
      const LoggedRun o = checked_run(name, {}, problem, 50000, seed);
      EXPECT_TRUE(problem.bounds().contains(o.result.best_x)) << name;
      EXPECT_LT(o.result.best_value - problem.box_optimum(), 1e-6) << name << " seed " << seed;
    }
  }
}

// N_init = 18 D at the start, non-increasing sizes, N_min at the end of the
// budget. The first completed generation also includes the initial population.
TEST(DeFamily, LshadePopulationShrinksLinearlyToTheMinimum) {
  const auto sphere = problem_registry().make("sphere", {{"dimension", 10}});
  for (const nlohmann::json& params :
       {nlohmann::json::object(), nlohmann::json{{"min_population", 6}, {"population", 50}}}) {
    const long n_init = params.value("population", 180L);
    const long n_min = params.value("min_population", 4L);
    const LoggedRun o = checked_run("lshade", params, *sphere, 20000, 3);
    const auto& sizes = o.log.generation_sizes;
    ASSERT_GT(sizes.size(), 10u);
    EXPECT_EQ(sizes.front(), 2 * n_init);
    for (std::size_t g = 2; g < sizes.size(); ++g) EXPECT_LE(sizes[g], sizes[g - 1]) << g;
    EXPECT_EQ(sizes.back(), n_min) << params.dump();
    // Linear in the evaluations: half way through the budget the population
    // is about half way between N_init and N_min.
    std::int64_t spent = 0;
    std::int64_t size_at_half = 0;
    for (const auto s : sizes) {
      spent += s;
      if (spent >= 10000) {
        size_at_half = s;
        break;
      }
    }
    const double planned = 0.5 * static_cast<double>(n_init + n_min);
    EXPECT_NEAR(static_cast<double>(size_at_half), planned, 0.05 * planned) << params.dump();
  }
}

TEST(DeFamily, BitIdenticalAcrossThreadCounts) {
  const CornerSphere problem(6);
  for (const std::string name : {"lshade", "jade", "jde"}) {
    for (const nlohmann::json& params :
         {nlohmann::json::object(), nlohmann::json{{"population", 12}},
          nlohmann::json{{"population", 16}, {"reductions", 2}}}) {
      if (name != "jde" && params.contains("reductions")) continue;
      const LoggedRun one = checked_run(name, params, problem, 4000, 21, 1);
      const LoggedRun two = checked_run(name, params, problem, 4000, 21, 2);
      const LoggedRun four = checked_run(name, params, problem, 4000, 21, 4);
      EXPECT_EQ(one.log.values, two.log.values) << name;
      EXPECT_EQ(one.log.values, four.log.values) << name;
      EXPECT_EQ(one.result.best_x, four.result.best_x) << name;
      EXPECT_EQ(one.log.generation_sizes, four.log.generation_sizes) << name;
    }
  }
}

// The binomial crossover draws what the plain loop
//   u_j = half j % 2 (low, high) of output j / 2 of next_u64() times 2^-32
//   if (j == jrand || u_j < cr) out_j = repair(v_j) else out_j = x_j
// draws (the output count restarting at each block of 64, which is even, so
// the same), in the same order, and writes the same components, for
// dimensions below, at and above its block of 64 and for jrand anywhere.
TEST(DeFamily, BinomialCrossoverMatchesThePlainLoop) {
  for (const Eigen::Index d : {1, 7, 64, 65, 130}) {
    const Bounds box{Vector::Constant(d, -1.0), Vector::Constant(d, 2.0)};
    Rng setup(static_cast<std::uint64_t>(d));
    Vector x(d), v(d);
    for (Eigen::Index j = 0; j < d; ++j) {
      x(j) = setup.uniform(-1.0, 2.0);
      v(j) = setup.uniform(-3.0, 4.0);  // some components leave the box
    }
    for (const Eigen::Index jrand : {Eigen::Index{0}, d / 2, d - 1}) {
      for (const double cr : {0.0, 0.3, 0.9, 1.0}) {
        Rng plain(99), blocked(99);
        Vector expected(d), got(d);
        std::uint64_t word = 0;
        for (Eigen::Index j = 0; j < d; ++j) {
          if (j % 2 == 0) word = plain.next_u64();
          const double u =
              static_cast<double>(j % 2 == 0 ? word & 0xFFFFFFFFULL : word >> 32) * 0x1.0p-32;
          expected(j) = (j == jrand || u < cr)
                            ? midpoint_repair(v(j), x(j), box.lower(j), box.upper(j))
                            : x(j);
        }
        binomial_crossover(
            x.data(), d, jrand, cr, box, blocked, [&](Eigen::Index j) { return v(j); }, got.data());
        EXPECT_EQ(got, expected) << "d " << d << " jrand " << jrand << " cr " << cr;
        EXPECT_EQ(plain.next_u64(), blocked.next_u64()) << "d " << d << " cr " << cr;
      }
    }
  }
}

// rank_top / rank_worst: the first / last entries of ranked(), ties by index.
TEST(DeFamily, PartialRankingsMatchTheFullRanking) {
  Rng rng(5);
  for (const Eigen::Index n : {1, 2, 9, 60, 541}) {
    Eigen::VectorXd values(n);
    for (Eigen::Index i = 0; i < n; ++i) values(i) = std::floor(10.0 * rng.uniform());  // ties
    const std::vector<Eigen::Index> full = ranked(values);
    std::vector<Eigen::Index> part;
    for (const Eigen::Index k : {Eigen::Index{1}, (n + 1) / 2, n}) {
      rank_top(values, k, part);
      EXPECT_EQ(part, std::vector<Eigen::Index>(full.begin(), full.begin() + k)) << n << " " << k;
      rank_worst(values, k, part);
      EXPECT_EQ(part, std::vector<Eigen::Index>(full.rbegin(), full.rbegin() + k)) << n << " " << k;
    }
  }
}

// The Cauchy draws of jade and lshade: tan(pi t) within a few units in the
// last place of the C library's tan where pi t is well conditioned (|t| <=
// 1/4; beyond, against 1 / tan(pi (1/2 - |t|)), since near the pole the
// rounding of pi t itself dominates std::tan(pi t)), odd, and finite up to
// t = +-1/2.
TEST(DeFamily, TanPiMatchesTheCLibrary) {
  constexpr double kPi = 3.14159265358979323846;
  for (int k = -50000; k <= 50000; ++k) {
    const double t = 0.5 * k / 50000.0;
    const double a = std::abs(t);
    const double expected =
        a <= 0.25 ? std::tan(kPi * t) : std::copysign(1.0 / std::tan(kPi * (0.5 - a)), t);
    if (k == 50000 || k == -50000) continue;  // 1 / tan(0)
    EXPECT_NEAR(tan_pi(t), expected, 4e-15 * std::abs(expected)) << t;
    EXPECT_EQ(tan_pi(-t), -tan_pi(t)) << t;
  }
  EXPECT_EQ(tan_pi(0.0), 0.0);
  EXPECT_GT(tan_pi(0.5 - 1e-12), 1e11);
}

// dynNP-jDE: with reductions R the population halves after each of R + 1
// equal shares of the budget but the last (40 -> 20 -> 10 here).
TEST(DeFamily, JdePopulationHalvesAtEqualSharesOfTheBudget) {
  const auto sphere = problem_registry().make("sphere", {{"dimension", 5}});
  const LoggedRun o = checked_run(
      "jde", {{"population", 40}, {"reductions", 2}, {"restarts", "off"}}, *sphere, 6000, 4);
  const auto& sizes = o.log.generation_sizes;
  ASSERT_GT(sizes.size(), 3u);
  EXPECT_EQ(sizes.front(), 80);  // the initial population and the first trials
  std::int64_t spent = 0;
  for (std::size_t g = 0; g < sizes.size(); ++g) {
    const std::int64_t expected = spent >= 4000 ? 10 : spent >= 2000 ? 20 : 40;
    if (g > 0) {
      EXPECT_EQ(sizes[g], std::min<std::int64_t>(expected, 6000 - spent)) << g;
    }
    spent += sizes[g];
  }
  EXPECT_EQ(o.result.evaluations, 6000);
}

TEST(DeFamily, ParametersAreValidated) {
  EXPECT_THROW((void)optimizer_registry().make("lshade", {{"population", 3}}), ConfigError);
  EXPECT_THROW(
      (void)optimizer_registry().make("lshade", {{"population", 10}, {"min_population", 20}}),
      ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("lshade", {{"memory", 0}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("jade", {{"population", 3}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("jde", {{"tau1", 1.5}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("jde", {{"reductions", -1}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("jde", {{"F_lower", -0.5}}), ConfigError);
  EXPECT_NO_THROW((void)optimizer_registry().make("jde", {{"F_lower", 0.1}, {"F_upper", 0.9}}));
  EXPECT_THROW((void)optimizer_registry().make("de", {{"strategy", "rand2bin"}}), ConfigError);
}

}  // namespace optbench
