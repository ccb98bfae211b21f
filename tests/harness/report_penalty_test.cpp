// The report of a problem where no design is feasible: every final value of
// an optimiser is a penalty, which stats.json says (all_penalty), and no
// target is derived from penalty values, so no run "succeeds" on one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../harness/report.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(ReportPenalties, EveryValueAPenaltyIsSaidAndGivesNoTargets) {
  const fs::path dir = fs::temp_directory_path() / "optbench_report_penalty_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A mode x2' = x2 that no input reaches: no weighting has a stabilising
  // LQI design, so every evaluation is the design-failure penalty.
  const json plant = {{"format", "optbench-lqi-plant/1"},
                      {"states", {"x", "x2"}},
                      {"inputs", {"u"}},
                      {"outputs", {"y"}},
                      {"A", {{-1.0, 0.0}, {0.0, 1.0}}},
                      {"B", {{1.0}, {0.0}}},
                      {"C", {{1.0, 0.0}}},
                      {"tracked", {"y"}},
                      {"weights",
                       {{"groups",
                         {{{"name", "q_x"}, {"states", {"x"}}},
                          {{"name", "q_int"}, {"states", {"int_y"}}},
                          {{"name", "r"}, {"inputs", {"u"}}}}},
                        {"fixed_states", {{"x2", 1.0}}}}},
                      {"experiments",
                       {{"steps", {{{"output", "y"}, {"amplitude", 1.0}}}},
                        {"duration", 5.0},
                        {"sample_time", 0.01}}}};
  const fs::path plant_file = dir / "uncontrollable.json";
  std::ofstream(plant_file) << plant.dump();
  json s = json::parse(R"({
    "name": "penalty", "master_seed": 3, "runs": 3, "budget": {"evaluations": 30},
    "optimizers": [{"label": "de", "name": "de", "parameters": {"population": 5}}]
  })");
  s["problems"] = {
      {{"label", "bad"}, {"name", "lqi-tuning"}, {"options", {{"plant", plant_file.string()}}}}};
  const fs::path out = dir / "results";
  RunnerOptions options;
  options.quiet = true;
  options.threads = 1;
  run_suite(parse_suite(s), out, options);
  const json stats = compute_report_stats(out);
  ASSERT_EQ(stats["problems"].size(), 1u);
  const json& p = stats["problems"][0];
  EXPECT_TRUE(p["has_outcome"].get<bool>());
  EXPECT_TRUE(p["targets"].empty()) << p["targets"].dump();
  EXPECT_NE(p["targets_source"].get<std::string>().find("every final value is a penalty"),
            std::string::npos)
      << p["targets_source"];
  ASSERT_EQ(p["optimizers"].size(), 1u);
  EXPECT_TRUE(p["optimizers"][0]["all_penalty"].get<bool>());
  EXPECT_EQ(p["optimizers"][0]["penalty_runs"].get<int>(), 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace optbench
