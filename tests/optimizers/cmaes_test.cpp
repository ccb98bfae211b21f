// CMA-ES and random search: convergence to 1e-8 at the budgets the
// literature states (10^4 D evaluations), the restart schemes' population
// sizes, the box, determinism across thread counts and bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/optimizer.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"
#include "tests/support/evaluation_log.hpp"

namespace optbench {
namespace {

// A run, its evaluations checked against the exact budget, and the first
// evaluation within 1e-8 of the optimum (-1 if none).
struct Outcome {
  RunResult result;
  std::int64_t hit;
  std::vector<std::int64_t> per_iteration;
  bool inside;
};

Outcome run(const std::string& optimizer, const nlohmann::json& params, const std::string& problem,
            const nlohmann::json& options, std::int64_t budget, std::uint64_t seed) {
  const auto opt = optimizer_registry().make(optimizer, params);
  const auto prob = problem_registry().make(problem, options);
  testing::LoggedRun r = testing::logged_run(*opt, *prob, budget, seed);
  EXPECT_EQ(r.result.evaluations, budget) << optimizer << " on " << problem;
  const std::int64_t hit = r.log.first_below(prob->known_optimum().value_or(0.0) + 1e-8);
  return {std::move(r.result), hit, std::move(r.log.generation_sizes), r.log.inside};
}

constexpr int kD = 10;
constexpr std::int64_t kBudget = 10000 * kD;    // 10^4 D, the bar of Hansen 2009
constexpr std::int64_t kLambdaDefault = 4 + 6;  // 4 + floor(3 ln 10)

TEST(Cmaes, SolvesClassicSphereAndRosenbrockAt10D) {
  for (const char* problem : {"sphere", "rosenbrock"})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto o = run("cmaes", {}, problem, {{"dimension", kD}}, kBudget, seed);
      EXPECT_GT(o.hit, 0) << problem << " seed " << seed << " best " << o.result.best_value;
      EXPECT_TRUE(o.inside);
    }
}

// BBOB f1 sphere, f2 separable ellipsoid, f8 Rosenbrock, several instances,
// each with the default (BIPOP) and the IPOP scheme.
TEST(Cmaes, SolvesBbobSphereEllipsoidRosenbrockOnEveryInstanceTried) {
  for (const char* scheme : {"bipop", "ipop"})
    for (int f : {1, 2, 8})
      for (int instance = 1; instance <= 5; ++instance) {
        const auto o = run("cmaes", {{"restarts", scheme}}, "bbob",
                           {{"function", f}, {"instance", instance}, {"dimension", kD}}, kBudget,
                           static_cast<std::uint64_t>(100 * f + instance));
        EXPECT_GT(o.hit, 0) << scheme << " f" << f << " i" << instance << " best "
                            << o.result.best_value;
      }
}

// The rotated ellipsoid (f10) needs the full covariance matrix: a method
// without it would not get within 1e-8 at this budget.
TEST(Cmaes, SolvesRotatedEllipsoid) {
  const auto o =
      run("cmaes", {}, "bbob", {{"function", 10}, {"instance", 1}, {"dimension", kD}}, kBudget, 3);
  EXPECT_GT(o.hit, 0) << o.result.best_value;
}

// Rastrigin forces many restarts. IPOP: lambda_def, 2 lambda_def, 4 ... in
// order, one doubling per restart.
TEST(Cmaes, IpopDoublesThePopulationAtEachRestart) {
  const auto o = run("cmaes", {{"restarts", "ipop"}}, "rastrigin", {{"dimension", kD}}, 200000, 4);
  std::vector<std::int64_t> sizes;
  for (auto s : o.per_iteration)
    if (sizes.empty() || sizes.back() != s) sizes.push_back(s);
  ASSERT_GE(sizes.size(), 3u) << "expected at least two restarts";
  for (std::size_t i = 0; i < sizes.size(); ++i)
    EXPECT_EQ(sizes[i], kLambdaDefault << i) << "run " << i;
}

// BIPOP: the large-regime runs double lambda in order; every other run has
// lambda_def <= lambda <= the last large lambda (Hansen 2009).
TEST(Cmaes, BipopInterleavesDoublingAndSmallRuns) {
  const auto o = run("cmaes", {}, "rastrigin", {{"dimension", kD}}, 200000, 5);
  std::vector<std::int64_t> sizes;
  for (auto s : o.per_iteration)
    if (sizes.empty() || sizes.back() != s) sizes.push_back(s);
  ASSERT_GE(sizes.size(), 3u);
  EXPECT_EQ(sizes.front(), kLambdaDefault);
  std::int64_t large = kLambdaDefault;
  int doublings = 0, small_runs = 0;
  for (std::size_t i = 1; i < sizes.size(); ++i) {
    if (sizes[i] == 2 * large) {
      large *= 2;
      ++doublings;
    } else {
      EXPECT_GE(sizes[i], kLambdaDefault);
      EXPECT_LE(sizes[i], large) << "run " << i;
      ++small_runs;
    }
  }
  EXPECT_GE(doublings, 2);
  EXPECT_GE(small_runs, 1);
}

TEST(Cmaes, WithoutRestartSchemeThePopulationStaysDefault) {
  const auto o = run("cmaes", {{"restarts", "none"}}, "rastrigin", {{"dimension", kD}}, 50000, 6);
  for (auto s : o.per_iteration) EXPECT_EQ(s, kLambdaDefault);
}

TEST(Cmaes, GivenPopulationIsTheFirstLambda) {
  const auto o = run("cmaes", {{"population", 32}, {"restarts", "ipop"}}, "rastrigin",
                     {{"dimension", kD}}, 50000, 7);
  ASSERT_FALSE(o.per_iteration.empty());
  EXPECT_EQ(o.per_iteration.front(), 32);
}

// Large sigma0 puts most samples outside the box: both repairs keep every
// evaluated point inside, and the run still converges on the sphere.
TEST(Cmaes, EveryEvaluationIsInsideTheBox) {
  for (const char* boundary : {"reflect", "resample"}) {
    const auto o = run("cmaes", {{"boundary", boundary}, {"sigma0", 3.0}}, "sphere",
                       {{"dimension", 5}}, 20000, 8);
    EXPECT_TRUE(o.inside) << boundary;
    EXPECT_LT(o.result.best_value, 1e-8) << boundary;
  }
  // BBOB f5's optimum is a corner of the box.
  const auto o = run("cmaes", {}, "bbob", {{"function", 5}, {"dimension", kD}}, 20000, 9);
  EXPECT_TRUE(o.inside);
  EXPECT_GT(o.hit, 0) << o.result.best_value;
}

TEST(Cmaes, BitIdenticalOnOneAndFourThreads) {
  for (const char* optimizer : {"cmaes", "random"}) {
    RunResult one, four;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = run(optimizer, {}, "bbob", {{"function", 15}, {"dimension", kD}}, 30000, 11).result;
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 4);
      four = run(optimizer, {}, "bbob", {{"function", 15}, {"dimension", kD}}, 30000, 11).result;
    }
    EXPECT_EQ(one.best_value, four.best_value) << optimizer;
    EXPECT_TRUE(one.best_x == four.best_x) << optimizer;
  }
}

TEST(Cmaes, RejectsBadParameters) {
  EXPECT_THROW((void)optimizer_registry().make("cmaes", {{"population", 3}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("cmaes", {{"restarts", "lbfgs"}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("cmaes", {{"sigma0", 0.0}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("cmaes", {{"boundary", "clip"}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("random", {{"batch", 0}}), ConfigError);
}

// Random search: batches of the stated size, inside the box, and on the
// sphere in 2-D it gets close (the expected best of N uniform draws shrinks
// like 1/N there) but nowhere near CMA-ES at equal budget in 10-D.
TEST(RandomSearch, BatchesBoxAndBaselineQuality) {
  const auto o = run("random", {{"batch", 64}}, "sphere", {{"dimension", 2}}, 10000, 1);
  EXPECT_TRUE(o.inside);
  ASSERT_FALSE(o.per_iteration.empty());
  for (std::size_t i = 0; i + 1 < o.per_iteration.size(); ++i) EXPECT_EQ(o.per_iteration[i], 64);
  EXPECT_LT(o.result.best_value, 20.0);  // box [-100, 100]^2: E[best] ~ 4e4 / (pi N) ~ 1.3
  const double random10 =
      run("random", {}, "sphere", {{"dimension", kD}}, 20000, 2).result.best_value;
  const double cmaes10 =
      run("cmaes", {}, "sphere", {{"dimension", kD}}, 20000, 2).result.best_value;
  EXPECT_GT(random10, 1e3);
  EXPECT_LT(cmaes10, 1e-8);
}

}  // namespace
}  // namespace optbench
