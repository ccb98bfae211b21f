#pragma once
// Runs of an optimiser as the optimiser and evaluator tests make them, each
// checked against the optimiser contract: exactly the budget, every
// evaluation seen by the observers in order, inside the box, finite.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"
#include "tests/support/evaluation_log.hpp"

namespace optbench::testing {

inline LoggedRun checked_run(const Optimizer& optimizer, const Problem& problem,
                             std::int64_t budget, std::uint64_t seed, int threads = 1) {
  LoggedRun r = logged_run(optimizer, problem, budget, seed, threads);
  const std::string who = optimizer.name() + " on " + problem.name();
  EXPECT_EQ(r.result.evaluations, budget) << who;
  EXPECT_EQ(r.log.last, budget) << who << ": evaluations seen by the observers";
  EXPECT_TRUE(r.log.in_order) << who;
  EXPECT_TRUE(r.log.inside) << who << " evaluated a point outside the box";
  EXPECT_TRUE(r.log.finite) << who;
  return r;
}

// The registered optimiser `optimizer` with `params`.
inline LoggedRun checked_run(const std::string& optimizer, const nlohmann::json& params,
                             const Problem& problem, std::int64_t budget, std::uint64_t seed,
                             int threads = 1) {
  return checked_run(*optimizer_registry().make(optimizer, params), problem, budget, seed, threads);
}

// The best value of a checked run on the registered problem `problem` in
// `dimension` variables.
inline double best_after(const std::string& optimizer, const nlohmann::json& params,
                         const std::string& problem, int dimension, std::int64_t budget,
                         std::uint64_t seed) {
  const auto prob = problem_registry().make(problem, {{"dimension", dimension}});
  return checked_run(optimizer, params, *prob, budget, seed).result.best_value;
}

}  // namespace optbench::testing
