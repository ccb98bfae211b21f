// The helicopter design chain and fitness (problems/helicopter, DEFINITION.md sections
// 2-5) over the search box and far beyond it, on ill-conditioned models and
// on model files with uncontrollable modes: design_controller() must report
// a status (never throw for numerical trouble) and the fitness must always be
// finite (DEFINITION.md section 5: "F is always finite: never NaN, never infinite").
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "../../../core/errors.hpp"
#include "../../../core/rng.hpp"
#include "../../../problems/helicopter/design.hpp"
#include "../../../problems/helicopter/problem.hpp"

namespace optbench::reliability {
namespace {

using nlohmann::json;

struct FitnessTally {
  std::map<std::string, int> outcomes;  // ok / design_failed / unstable / ConfigError
  int non_finite = 0;
  int untyped = 0;
  void evaluate(const heli::HelicopterProblem& problem, const Vector& z) {
    try {
      const heli::Fitness f = problem.evaluate_details(z);
      if (!std::isfinite(f.f)) {
        ++non_finite;
        ADD_FAILURE() << "non-finite fitness " << f.f << " at z = " << z.transpose();
      }
      ++outcomes[f.outcome == heli::Fitness::Outcome::ok              ? "ok"
                 : f.outcome == heli::Fitness::Outcome::design_failed ? "design_failed"
                                                                      : "unstable"];
    } catch (const ConfigError&) {
      ++outcomes["ConfigError"];
    } catch (const std::exception& e) {
      ++untyped;
      ADD_FAILURE() << "exception " << e.what() << " at z = " << z.transpose();
    }
  }
  void print(const std::string& name) const {
    std::cout << "[robustness] " << name << ":";
    for (const auto& [k, v] : outcomes) std::cout << " " << k << " " << v;
    std::cout << ", non-finite " << non_finite << ", untyped exceptions " << untyped << "\n";
  }
};

TEST(HelicopterRobustness, FitnessFiniteOverTheBoxAndBeyond) {
  const heli::HelicopterProblem problem(heli::mettler_r50());
  Rng rng(3);
  FitnessTally inside, beyond, corners;
  for (int k = 0; k < 60; ++k) {
    Vector z(8);
    for (auto& zi : z) zi = rng.uniform(-2.0, 4.0);
    inside.evaluate(problem, z);
  }
  for (int k = 0; k < 60; ++k) {
    Vector z(8);
    for (auto& zi : z) zi = rng.uniform(-30.0, 30.0);
    beyond.evaluate(problem, z);
  }
  const double extremes[] = {-400.0, -300.0, -30.0, 30.0, 300.0, 400.0};
  for (double a : extremes)
    for (double b : extremes) {
      Vector z(8);
      z << a, a, a, b, b, b, b, a;
      corners.evaluate(problem, z);
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    Vector z = Vector::Constant(8, 1.0);
    z(3) = bad;
    corners.evaluate(problem, z);
    z = Vector::Constant(8, bad);
    corners.evaluate(problem, z);
  }
  inside.print("helicopter fitness, z in [-2,4]^8");
  beyond.print("helicopter fitness, z in [-30,30]^8");
  corners.print("helicopter fitness, z corners +-400, NaN, inf");
}

TEST(HelicopterRobustness, IllConditionedModelsGiveFiniteFitness) {
  Rng rng(5);
  FitnessTally tally;
  Vector z(8);
  z << 3, 3, 3, 0, 0, 0, 0, 0;
  for (int k = 0; k < 40; ++k) {
    heli::Model model = heli::mettler_r50();
    for (auto& v : model.values) {
      v *= std::pow(10.0, rng.uniform(-6.0, 6.0));
      if (rng.uniform() < 0.2) v = -v;
    }
    try {
      const heli::HelicopterProblem problem(model);
      tally.evaluate(problem, z);
    } catch (const ConfigError&) {
      ++tally.outcomes["ConfigError (construction)"];
    }
  }
  for (double scale : {1e-8, 1e8}) {
    heli::Model model = heli::mettler_r50();
    for (auto& v : model.values) v *= scale;
    try {
      const heli::HelicopterProblem problem(model);
      tally.evaluate(problem, z);
    } catch (const ConfigError&) {
      ++tally.outcomes["ConfigError (construction)"];
    }
  }
  tally.print("helicopter fitness, ill-conditioned models");
}

// Model files with an uncontrollable mode: no cyclic authority on the flapping
// (A_lat = A_lon = B_lat = B_lon = 0), or no pedal (N_ped = 0), or no
// collective (Z_col = N_col = 0, which makes G_a singular). Each must give the
// design-failure penalty, not a crash or NaN.
TEST(HelicopterRobustness, UncontrollableModelFilesArePenalised) {
  const std::vector<std::vector<std::string>> zeroed = {
      {"A_lat", "A_lon", "B_lat", "B_lon"}, {"N_ped"}, {"Z_col", "N_col"}};
  Vector z(8);
  z << 3, 3, 3, 0, 0, 0, 0, 0;
  for (const auto& names : zeroed) {
    json document = heli::model_to_json(heli::mettler_r50());
    for (const auto& name : names) document["parameters"][name]["value"] = 0.0;
    const heli::Model model = heli::model_from_json(document, "uncontrollable.json");
    const heli::Design design = heli::design_controller(model, heli::Weights::from_exponents(z));
    EXPECT_NE(design.status, heli::DesignStatus::ok) << names.front();
    const heli::HelicopterProblem problem(model);
    const heli::Fitness f = problem.evaluate_details(z);
    EXPECT_EQ(f.outcome, heli::Fitness::Outcome::design_failed) << names.front();
    EXPECT_EQ(f.f, heli::design_failure_penalty) << names.front();
  }
}

}  // namespace
}  // namespace optbench::reliability
