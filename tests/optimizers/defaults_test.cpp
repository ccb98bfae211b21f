// The default parameters of de, ga and pso against stated thresholds on the
// 30-D functions at 200,000 evaluations with 20 individuals (the comparison
// setting against pagmo2), and the "ma2017" presets that keep the paper
// study's earlier settings. Measured medians (seeds 1-5) are in the comments
// and in the optimisers' headers; each threshold leaves a wide margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../core/optimizer.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"

namespace optbench {
namespace {

std::vector<double> finals(const std::string& optimizer, const nlohmann::json& params,
                           const std::string& problem, int dimension, std::int64_t budget,
                           int seeds) {
  const auto opt = optimizer_registry().make(optimizer, params);
  const auto prob = problem_registry().make(problem, {{"dimension", dimension}});
  std::vector<double> out;
  const Termination termination{budget, {}, {}};
  for (int s = 1; s <= seeds; ++s)
    out.push_back(optimize(*opt, *prob, termination, static_cast<std::uint64_t>(s)).best_value);
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

constexpr std::int64_t kDefaultsBudget = 200000;

}  // namespace

// Medians: de 2.4e-60 (paper preset: 129; pagmo2 `de` rand/1/exp: 1.2e-56).
TEST(Defaults, DeSolvesSphere30WithTwentyVectors) {
  for (double f : finals("de", {}, "sphere", 30, kDefaultsBudget, 5)) EXPECT_LT(f, 1e-40);
  EXPECT_GT(median(finals("de", {{"preset", "ma2017"}, {"population", 20}}, "sphere", 30,
                          kDefaultsBudget, 3)),
            1.0);
}

// Medians: ga 3.4e-7 (paper preset: 16; pagmo2 `sga` with the paper's settings: 0.61).
TEST(Defaults, GaGetsCloseOnSphere30) {
  for (double f : finals("ga", {}, "sphere", 30, kDefaultsBudget, 5)) EXPECT_LT(f, 1e-4);
  EXPECT_GT(median(finals("ga", {{"preset", "ma2017"}}, "sphere", 30, kDefaultsBudget, 3)), 1.0);
}

// Median: pso 3.3e-97 (gbest 1.4e-105, pagmo2 `pso` defaults 2.2e-102).
TEST(Defaults, PsoSolvesSphere30) {
  for (double f : finals("pso", {}, "sphere", 30, kDefaultsBudget, 5)) EXPECT_LT(f, 1e-50);
}

// Seeds 1-7, medians: ring (default) 48.8, gbest (paper preset) 64.7,
// pagmo2 `pso` defaults 53.7.
TEST(Defaults, PsoRingBeatsGbestOnRastrigin30) {
  const double ring = median(finals("pso", {}, "rastrigin", 30, kDefaultsBudget, 7));
  const double gbest =
      median(finals("pso", {{"preset", "ma2017"}}, "rastrigin", 30, kDefaultsBudget, 7));
  EXPECT_LT(ring, 55.0);
  EXPECT_LT(ring, gbest);
}

TEST(Defaults, PaperPresetsRecordTheEarlierSettings) {
  const auto ga = optimizer_registry().make("ga", {{"preset", "ma2017"}})->parameters();
  EXPECT_EQ(ga.at("population"), 20);
  EXPECT_EQ(ga.at("crossover"), 0.8);
  EXPECT_EQ(ga.at("mutation"), 0.2);
  EXPECT_EQ(ga.at("eta_c"), 15.0);
  EXPECT_EQ(ga.at("eta_m"), 20.0);
  EXPECT_EQ(ga.at("elites"), 1);
  EXPECT_EQ(ga.at("tournament"), 2);
  const auto de = optimizer_registry().make("de", {{"preset", "ma2017"}})->parameters();
  EXPECT_EQ(de.at("strategy"), "rand1bin");
  EXPECT_EQ(de.at("F"), 0.5);
  EXPECT_EQ(de.at("CR"), 0.9);
  EXPECT_EQ(de.at("population"), 0);  // 10 D
  const auto pso = optimizer_registry().make("pso", {{"preset", "ma2017"}})->parameters();
  EXPECT_EQ(pso.at("topology"), "gbest");
  // Given fields win over the preset.
  const auto ga_given =
      optimizer_registry().make("ga", {{"preset", "ma2017"}, {"eta_c", 2.0}})->parameters();
  EXPECT_EQ(ga_given.at("eta_c"), 2.0);
  EXPECT_EQ(ga_given.at("crossover"), 0.8);
  const auto de_given = optimizer_registry()
                            .make("de", {{"preset", "ma2017"}, {"strategy", "best1bin"}})
                            ->parameters();
  EXPECT_EQ(de_given.at("strategy"), "best1bin");
  EXPECT_EQ(de_given.at("F"), 0.5);
}

TEST(Defaults, DefaultsAreRecorded) {
  const auto ga = optimizer_registry().make("ga", nlohmann::json::object())->parameters();
  EXPECT_EQ(ga.at("preset"), "default");
  EXPECT_EQ(ga.at("crossover"), 0.9);
  EXPECT_EQ(ga.at("mutation"), -1.0);  // 1/D
  EXPECT_EQ(ga.at("eta_c"), 20.0);
  const auto de = optimizer_registry().make("de", nlohmann::json::object())->parameters();
  EXPECT_EQ(de.at("strategy"), "rand1exp");
  EXPECT_EQ(de.at("F"), 0.8);
  EXPECT_EQ(de.at("CR"), 0.9);
  EXPECT_EQ(de.at("population"), 20);
}

}  // namespace optbench
