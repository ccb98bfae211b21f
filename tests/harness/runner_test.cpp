// The runner: determinism across thread counts, single-run reproduction,
// interruption (flag and real SIGINT) then resume equal to a straight run,
// atomic writes, and the convergence recorder's sampling.
#include <gtest/gtest.h>

#include <cstdlib>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/atomic_file.hpp"
#include "../../harness/convergence.hpp"
#include "../../harness/report.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/run_files.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Suite small_suite(int runs = 3) {
  json s = json::parse(R"({
    "name": "small", "master_seed": 42,
    "budget": {"evaluations": 600},
    "targets": [10.0, 0.1],
    "problems": [{"label": "sphere-4", "name": "sphere", "options": {"dimension": 4}},
                 {"label": "rastrigin-3", "name": "rastrigin", "options": {"dimension": 3}}],
    "optimizers": [{"label": "abc", "name": "abc", "parameters": {"preset": "ma2017"}},
                   {"label": "ga", "name": "ga"},
                   {"label": "de-best", "name": "de", "parameters": {"strategy": "best1bin", "population": 12}}]
  })");
  s["runs"] = runs;
  return parse_suite(s);
}

using optbench::testing::ScratchDir;

ScratchDir fresh_dir(const std::string& name) { return ScratchDir("optbench_runner_test_" + name); }

// Run files are compared without their wall time, the only field that may
// differ between two executions in one process.
using optbench::testing::run_files;

RunnerOptions quiet(int threads) {
  RunnerOptions o;
  o.threads = threads;
  o.quiet = true;
  return o;
}

TEST(Runner, BitIdenticalAcrossThreadCounts) {
  const Suite suite = small_suite();
  const auto one = fresh_dir("t1"), two = fresh_dir("t2");
  const auto s1 = run_suite(suite, one, quiet(1));
  const auto s2 = run_suite(suite, two, quiet(2));
  EXPECT_EQ(s1.completed, 18);
  EXPECT_EQ(s2.completed, 18);
  const auto a = run_files(one), b = run_files(two);
  ASSERT_EQ(a.size(), 18u);
  EXPECT_EQ(a, b);
  // The record carries its build, configuration, budget, seed, result and traces.
  const json& r = a.begin()->second;
  for (const char* key : {"build", "problem", "optimizer", "budget", "seed", "result",
                          "convergence", "per_iteration"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_TRUE(r["build"].contains("git_commit"));
  EXPECT_EQ(r["result"]["evaluations"], 600);
  EXPECT_EQ(r["convergence"]["evaluations"].back(), 600);
}

TEST(Runner, SingleRunReproducesItsSuiteRun) {
  const Suite suite = small_suite();
  const auto all = fresh_dir("all"), single = fresh_dir("single");
  run_suite(suite, all, quiet(2));
  RunnerOptions only = quiet(1);
  only.only = {"rastrigin-3/de-best/2"};
  const auto s = run_suite(suite, single, only);
  EXPECT_EQ(s.completed, 1);
  const auto a = run_files(all), b = run_files(single);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.begin()->first, "runs/rastrigin-3/de-best/run-0002.json");
  EXPECT_EQ(a.at(b.begin()->first), b.begin()->second);
  RunnerOptions bad = quiet(1);
  bad.only = {"rastrigin-3/de-best/3"};
  EXPECT_THROW(run_suite(suite, single, bad), ConfigError);
}

TEST(Runner, InterruptedThenResumedEqualsStraightRun) {
  const Suite suite = small_suite();
  const auto straight = fresh_dir("straight"), resumed = fresh_dir("resumed");
  run_suite(suite, straight, quiet(2));

  std::atomic<bool> cancel{false};
  int written = 0;
  RunnerOptions first = quiet(2);
  first.cancel = &cancel;
  first.on_run_written = [&](const RunRecord&) {
    if (++written == 5) cancel = true;
  };
  const auto s1 = run_suite(suite, resumed, first);
  EXPECT_TRUE(s1.interrupted);
  EXPECT_LT(s1.completed, 18);
  EXPECT_EQ(run_files(resumed).size(), static_cast<std::size_t>(s1.completed));

  RunnerOptions second = quiet(1);
  second.resume = true;
  const auto s2 = run_suite(suite, resumed, second);
  EXPECT_FALSE(s2.interrupted);
  EXPECT_EQ(s2.skipped, s1.completed);
  EXPECT_EQ(s2.completed, 18 - s1.completed);
  EXPECT_EQ(run_files(straight), run_files(resumed));
}

TEST(Runner, SigintStopsCleanlyAndResumes) {
  const Suite suite = small_suite(4);
  const auto straight = fresh_dir("sig_straight"), resumed = fresh_dir("sig_resumed");
  run_suite(suite, straight, quiet(1));
  int written = 0;
  RunnerOptions first = quiet(2);
  first.handle_sigint = true;  // the real handler, as `optbench run` installs it
  first.on_run_written = [&](const RunRecord&) {
    if (++written == 3) std::raise(SIGINT);
  };
  const auto s1 = run_suite(suite, resumed, first);
  EXPECT_TRUE(s1.interrupted);
  EXPECT_LT(s1.completed, 24);
  RunnerOptions second = quiet(2);
  second.resume = true;
  const auto s2 = run_suite(suite, resumed, second);
  EXPECT_EQ(s2.skipped + s2.completed, 24);
  EXPECT_EQ(run_files(straight), run_files(resumed));
}

TEST(Runner, ResumeRerunsTruncatedFiles) {
  // A writer killed mid-file (what atomic writes prevent) leaves a truncated
  // file; resume must not trust it.
  const Suite suite = small_suite(1);
  const auto dir = fresh_dir("truncated");
  run_suite(suite, dir, quiet(2));
  const auto before = run_files(dir);
  const fs::path victim = run_file_path(dir, "sphere-4", "ga", 0);
  const std::string text = testing::read_text(victim);
  std::ofstream(victim, std::ios::trunc) << text.substr(0, text.size() / 2);
  std::string why;
  EXPECT_FALSE(read_run_record(victim, &why).has_value());
  RunnerOptions again = quiet(2);
  again.resume = true;
  const auto s = run_suite(suite, dir, again);
  EXPECT_EQ(s.completed, 1);
  EXPECT_EQ(s.skipped, 5);
  EXPECT_EQ(run_files(dir), before);
}

TEST(Runner, RefusesAnotherSuitesDirectory) {
  const auto dir = fresh_dir("other");
  run_suite(small_suite(1), dir, quiet(2));
  EXPECT_THROW(run_suite(small_suite(2), dir, quiet(2)), ConfigError);
}

TEST(AtomicFile, FailureBeforeRenameLeavesNoFile) {
  const auto dir = fresh_dir("atomic");
  fs::create_directories(dir);
  const fs::path target = dir / "result.json";
  EXPECT_THROW(write_file_atomically(target, "{\"partial\": tr",
                                     [] { throw std::runtime_error("simulated crash"); }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir)) << "temporary file left behind";
  // Over an existing file, a failed write keeps the old content whole.
  write_file_atomically(target, "old");
  EXPECT_THROW(write_file_atomically(target, "new content",
                                     [] { throw std::runtime_error("simulated crash"); }),
               std::runtime_error);
  EXPECT_EQ(testing::read_text(target), "old");
  // A directory that does not exist: an error naming the path, nothing written.
  try {
    write_file_atomically(dir / "missing" / "x.json", "x");
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
}

TEST(Convergence, ImprovementsAndLogSpacedCheckpoints) {
  ConvergenceRecorder recorder;
  const Vector x = Vector::Zero(1);
  // best improves at evaluations 1 and 5, then stays flat until 120.
  for (std::int64_t e = 1; e <= 120; ++e) recorder.on_evaluation(e, x, 0.0, e < 5 ? 9.0 : 4.0);
  RunResult result;
  result.evaluations = 120;
  result.best_value = 4.0;
  recorder.on_finish(result);
  // Checkpoints ceil(10^(k/10)): 1 2 3 4 6 7 8 10 13 16 20 26 32 40 51 64 80 100;
  // plus the improvement at 5 and the last evaluation 120.
  const std::vector<std::int64_t> expected{1,  2,  3,  4,  5,  6,  7,  8,  10,  13,
                                           16, 20, 26, 32, 40, 51, 64, 80, 100, 120};
  EXPECT_EQ(recorder.trace().evaluations, expected);
  EXPECT_EQ(recorder.trace().best[3], 9.0);
  EXPECT_EQ(recorder.trace().best[4], 4.0);
}

TEST(Report, StatsAndCsvFromASmallSuite) {
  const auto dir = fresh_dir("report");
  run_suite(small_suite(3), dir, quiet(2));
  EXPECT_EQ(export_csv(dir), 18u);
  std::ifstream runs(dir / "runs.csv");
  std::string header;
  std::getline(runs, header);
  EXPECT_EQ(header.rfind("run_id,problem,", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(runs, line);) ++rows;
  EXPECT_EQ(rows, 18);
  const json s = compute_report_stats(dir);
  ASSERT_EQ(s["problems"].size(), 2u);
  EXPECT_EQ(s["problems"][0]["pairwise"].size(), 3u);  // 3 optimisers -> 3 pairs
  EXPECT_EQ(s["problems"][0]["optimizers"][0]["runs"], 3);
  EXPECT_FALSE(s["friedman"].is_null());
  ReportOptions no_plots;
  no_plots.plots = false;
  const auto outcome = write_report(dir, no_plots);
  EXPECT_TRUE(fs::exists(outcome.markdown));
  EXPECT_TRUE(fs::exists(dir / "stats.json"));
  // A missing interpreter: report.md is still written and the error says what to install.
  fs::remove(outcome.markdown);
  ReportOptions bad_python;
  bad_python.python = "/nonexistent/python3";
  const char* source = std::getenv("OPTBENCH_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "ctest sets OPTBENCH_SOURCE_DIR";
  bad_python.plot_script = std::string(source) + "/scripts/report.py";
  const auto failed = write_report(dir, bad_python);
  EXPECT_FALSE(failed.figures);
  EXPECT_TRUE(fs::exists(failed.markdown));
  EXPECT_NE(failed.figure_error.find("matplotlib"), std::string::npos) << failed.figure_error;
}

}  // namespace
}  // namespace optbench
