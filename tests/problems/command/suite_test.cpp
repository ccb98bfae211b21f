// Each run of a suite owns its program, counters and limits
// (Problem::instance_for_run): a run that crashes the program often gives the
// same run file alone (--only) as inside a suite of runs that crash it too,
// at any thread count, although the suite's crashes together pass max_starts.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../harness/runner.hpp"
#include "../../../harness/suite.hpp"
#include "tests/support/run_files.hpp"

namespace optbench {
namespace {

using nlohmann::json;

json suite_json(int max_starts) {
  const std::string program = std::string("python3 ") + OPTBENCH_TEST_SOURCE_DIR +
                              "/tests/problems/command/sphere_program.py --crash-above 0.6";
  return json{{"name", "command-runs"},
              {"master_seed", 11},
              {"runs", 3},
              {"budget", {{"evaluations", 60}}},
              {"problems", json::array({json{{"label", "c"},
                                             {"name", "command"},
                                             {"options",
                                              {{"command", program},
                                               {"dimension", 2},
                                               {"lower", -1.0},
                                               {"upper", 1.0},
                                               {"max_starts", max_starts},
                                               {"max_start_failures", 1000}}}}})},
              {"optimizers", json::array({json{{"label", "de"}, {"name", "de"}}})}};
}

RunnerOptions runner(int threads, std::vector<std::string> only = {}) {
  RunnerOptions o;
  o.threads = threads;
  o.quiet = true;
  o.only = std::move(only);
  return o;
}

TEST(CommandSuite, ARunIsTheSameAloneAndInASuite) {
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  // Each run alone needs fewer starts than this; the three together need more
  // (checked below from the run files).
  const int max_starts = 25;
  const Suite suite = parse_suite(suite_json(max_starts));
  const testing::ScratchDir alone("optbench_command_suite_alone"),
      together("optbench_command_suite_together");
  const auto a = run_suite(suite, alone.path(), runner(1, {"c/de/2"}));
  const auto b = run_suite(suite, together.path(), runner(2));
  EXPECT_EQ(a.failed, 0) << failure_report(a);
  EXPECT_EQ(b.failed, 0) << failure_report(b);
  const auto one = testing::run_files(alone.path(), testing::Volatile::wall_time_and_execution);
  const auto all = testing::run_files(together.path(), testing::Volatile::wall_time_and_execution);
  ASSERT_EQ(one.size(), 1u);
  ASSERT_EQ(all.size(), 3u);
  const auto& [name, file] = *one.begin();
  ASSERT_TRUE(all.count(name)) << name;
  EXPECT_EQ(file, all.at(name));
  // A failed evaluation is one crash, or two when its batch crashed first; each
  // crash is one restart. So each run alone stays within max_starts, and the
  // three together (sharing one limit) would not.
  std::int64_t failed = 0;
  for (const auto& [n, f] : all) {
    const auto run_failed = f.at("result").at("failed_evaluations").get<std::int64_t>();
    EXPECT_LE(1 + 2 * run_failed, max_starts) << n;
    failed += run_failed;
  }
  EXPECT_GT(3 + failed, max_starts) << "the runs together stay within max_starts: no test";
}

}  // namespace
}  // namespace optbench
