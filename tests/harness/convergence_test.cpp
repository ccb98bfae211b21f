// The convergence recorder's per-iteration trace stays bounded whatever the
// number of iterations (every one of the first kDenseIterations, log-spaced
// ones after, and the last), and run files carry the iteration numbers.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../../core/optimizer.hpp"
#include "../../harness/convergence.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

ConvergenceTrace iterate(std::int64_t iterations) {
  ConvergenceRecorder recorder;
  for (std::int64_t i = 1; i <= iterations; ++i)
    recorder.on_iteration(i, 5 * i, 1.0 / static_cast<double>(i));
  RunResult result;
  result.evaluations = 5 * iterations;
  result.best_value = 1.0 / static_cast<double>(iterations);
  result.iterations = iterations;
  recorder.on_finish(result);
  return recorder.trace();
}

TEST(ConvergenceIterations, EveryIterationUpToTheDenseLimit) {
  const ConvergenceTrace t = iterate(kDenseIterations);
  ASSERT_EQ(t.iterations.size(), static_cast<std::size_t>(kDenseIterations));
  EXPECT_EQ(dense_iteration_prefix(t), t.iterations.size());
  for (std::size_t i = 0; i < t.iterations.size(); ++i) {
    EXPECT_EQ(t.iterations[i], static_cast<std::int64_t>(i) + 1);
    EXPECT_EQ(t.iteration_evaluations[i], 5 * t.iterations[i]);
  }
}

TEST(ConvergenceIterations, TenMillionIterationsGiveABoundedDeterministicTrace) {
  const std::int64_t n = 10'000'000;  // DE, population 5, 5e7 evaluations
  const ConvergenceTrace t = iterate(n);
  // 1000 dense + 100 per decade over 10^3..10^7 (400) + the last one.
  EXPECT_LE(t.iterations.size(), 1402u);
  EXPECT_GE(t.iterations.size(), 1399u);
  EXPECT_EQ(t.iterations.size(), t.iteration_evaluations.size());
  EXPECT_EQ(t.iterations.size(), t.iteration_best.size());
  EXPECT_EQ(t.iterations.front(), 1);
  EXPECT_EQ(t.iterations.back(), n);
  EXPECT_EQ(t.iteration_evaluations.back(), 5 * n);
  EXPECT_EQ(t.iteration_best.back(), 1.0 / static_cast<double>(n));
  EXPECT_EQ(dense_iteration_prefix(t), static_cast<std::size_t>(kDenseIterations));
  for (std::size_t i = 1; i < t.iterations.size(); ++i) {
    ASSERT_LT(t.iterations[i - 1], t.iterations[i]);
    // Each kept entry is that iteration's own values.
    EXPECT_EQ(t.iteration_evaluations[i], 5 * t.iterations[i]);
  }
  // Log spacing: past the dense part, consecutive kept iterations differ by a
  // factor of at most 10^(1/100) (rounded up).
  for (std::size_t i = static_cast<std::size_t>(kDenseIterations); i + 1 < t.iterations.size(); ++i)
    EXPECT_LE(static_cast<double>(t.iterations[i]),
              static_cast<double>(t.iterations[i - 1]) * 1.0233 + 1.0);
  const ConvergenceTrace again = iterate(n);
  EXPECT_EQ(again.iterations, t.iterations);
  EXPECT_EQ(again.iteration_best, t.iteration_best);
}

TEST(ConvergenceIterations, LastIterationKeptWhenBetweenCheckpoints) {
  const ConvergenceTrace t = iterate(1030);  // checkpoints 1000, 1024, 1048, ...
  ASSERT_GE(t.iterations.size(), 3u);
  EXPECT_EQ(t.iterations[t.iterations.size() - 2], 1024);
  EXPECT_EQ(t.iterations.back(), 1030);
  EXPECT_EQ(t.iteration_evaluations.back(), 5150);
}

// One run of DE (population 5) on the 1-D sphere, written by the runner;
// returns the run file's JSON.
json run_file_of(const std::string& name, std::int64_t budget, std::uintmax_t* size = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("optbench_convergence_test_" + name);
  fs::remove_all(dir);
  json s = json::parse(R"({
    "name": "long", "master_seed": 7, "runs": 1,
    "problems": [{"label": "sphere-1", "name": "sphere", "options": {"dimension": 1}}],
    "optimizers": [{"label": "de", "name": "de", "parameters": {"population": 5}}]
  })");
  s["budget"] = {{"evaluations", budget}};
  RunnerOptions options;
  options.threads = 1;
  options.quiet = true;
  run_suite(parse_suite(s), dir, options);
  const fs::path file = run_file_path(dir, "sphere-1", "de", 0);
  EXPECT_TRUE(fs::exists(file));
  if (size) *size = fs::file_size(file);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove_all(dir);
  return json::parse(text.str());
}

// A real run of many iterations: the run file stays small and its
// per-iteration trace reads back with its iteration numbers.
TEST(ConvergenceIterations, ManyIterationRunWritesASmallRunFile) {
  std::uintmax_t size = 0;
  const json d = run_file_of("long", 200000, &size);
  // 40,000 iterations stored every one would be over 2 MB of JSON.
  EXPECT_LT(size, 200'000u);
  const RunRecord r = run_record_from_json(d);
  const auto iterations = d.at("result").at("iterations").get<std::int64_t>();
  const auto evaluations = d.at("result").at("evaluations").get<std::int64_t>();
  EXPECT_GT(iterations, 39000);
  // 1000 dense + 100 per decade from 10^3 to 4 10^4 (161) + the last.
  EXPECT_LE(r.trace.iterations.size(), 1000u + 161u + 1u);
  EXPECT_EQ(r.trace.iterations.front(), 1);
  EXPECT_EQ(r.trace.iterations.back(), iterations);
  EXPECT_LE(r.trace.iteration_evaluations.back(), evaluations);
  EXPECT_GT(r.trace.iteration_evaluations.back(), evaluations - 10);
  EXPECT_EQ(dense_iteration_prefix(r.trace), static_cast<std::size_t>(kDenseIterations));
}

// Run files written before the thinning hold every iteration without numbers.
TEST(ConvergenceIterations, OldRunFilesReadAsIterationsOneToN) {
  json d = run_file_of("old", 100);
  const auto n = d.at("per_iteration").at("best").size();
  ASSERT_GT(n, 2u);
  std::vector<std::int64_t> one_to_n(n);
  for (std::size_t i = 0; i < n; ++i) one_to_n[i] = static_cast<std::int64_t>(i) + 1;
  ASSERT_EQ(d.at("per_iteration").at("iterations").get<std::vector<std::int64_t>>(), one_to_n);
  d["per_iteration"].erase("iterations");
  EXPECT_EQ(run_record_from_json(d).trace.iterations, one_to_n);
  d["per_iteration"]["iterations"] = {1};
  EXPECT_THROW((void)run_record_from_json(d), std::runtime_error);
}

}  // namespace
}  // namespace optbench
