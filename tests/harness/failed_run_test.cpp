// Runs that fail (an optimiser that throws) fail alone: their files say
// "failed" with the error and no result, the suite goes on, export/report skip
// them, --resume re-runs them. Also: the suite's per-evaluation time limit,
// and the removal of stale *.partial temporaries at the start of a run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/optimizer.hpp"
#include "../../harness/atomic_file.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/report.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "../../optimizers/registry.hpp"
#include "tests/support/run_files.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using optbench::testing::comparable_run_file;
using optbench::testing::read_text;
using optbench::testing::ScratchDir;

ScratchDir failed_run_dir(const std::string& name) {
  return ScratchDir("optbench_failed_run_test_" + name);
}

// Two problems x three optimiser labels x 4 runs. "flaky" and "broken" are
// DE in the suite file; the test factory replaces them.
Suite suite_with_bad_optimizers() {
  return parse_suite(json::parse(R"({
    "name": "failing", "master_seed": 5, "runs": 4,
    "budget": {"evaluations": 400},
    "problems": [{"label": "sphere-3", "name": "sphere", "options": {"dimension": 3}},
                 {"label": "rastrigin-2", "name": "rastrigin", "options": {"dimension": 2}}],
    "optimizers": [{"label": "good", "name": "de"},
                   {"label": "flaky", "name": "de"},
                   {"label": "broken", "name": "de"}]
  })"));
}

// Whether a run of "flaky" throws: decided by the first draw of its stream,
// so the test can predict which runs fail from their seeds alone.
bool flaky_throws(std::uint64_t seed) {
  Rng rng(seed);
  return rng.uniform() < 0.5;
}

// Evaluates a batch, then throws (a std exception) on half of the seeds, else
// runs DE normally.
class FlakyOptimizer final : public Optimizer {
 public:
  FlakyOptimizer() : inner_(optimizer_registry().make("de", json::object())) {}
  [[nodiscard]] std::string name() const override { return "de"; }
  [[nodiscard]] json parameters() const override { return inner_->parameters(); }
  void run(Evaluator& evaluator, Rng& rng) const override {
    Rng probe = rng;
    if (probe.uniform() < 0.5) {
      Population p = Population::Constant(evaluator.bounds().dimension(), 7, 0.25);
      Eigen::VectorXd values;
      evaluator.evaluate(p, values);
      throw std::logic_error("injected optimiser bug: index out of range");
    }
    inner_->run(evaluator, rng);
  }

 private:
  std::unique_ptr<Optimizer> inner_;
};

// Always throws something that is not a std::exception.
class BrokenOptimizer final : public Optimizer {
 public:
  [[nodiscard]] std::string name() const override { return "de"; }
  [[nodiscard]] json parameters() const override { return json::object(); }
  void run(Evaluator&, Rng&) const override { throw 42; }
};

RunnerOptions with_bad_optimizers(int threads) {
  RunnerOptions o;
  o.threads = threads;
  o.quiet = true;
  o.make_optimizer = [](const SuiteOptimizer& so) -> std::unique_ptr<Optimizer> {
    if (so.label == "flaky") return std::make_unique<FlakyOptimizer>();
    if (so.label == "broken") return std::make_unique<BrokenOptimizer>();
    return optimizer_registry().make(so.name, so.parameters);
  };
  return o;
}

TEST(FailedRuns, ThrowingOptimizerFailsOnlyItsOwnRunsAndTheSuiteGoesOn) {
  const Suite suite = suite_with_bad_optimizers();
  const auto dir = failed_run_dir("suite");
  const RunnerSummary s = run_suite(suite, dir, with_bad_optimizers(2));

  // Which runs must fail, from the seeds alone.
  std::set<std::string> expected_failed;
  for (const auto& p : suite.problems)
    for (int run = 0; run < suite.runs; ++run) {
      expected_failed.insert(p.label + "/broken/" + std::to_string(run));
      if (flaky_throws(derive_run_seed(suite.master_seed, p.label, "flaky", run)))
        expected_failed.insert(p.label + "/flaky/" + std::to_string(run));
    }
  ASSERT_GT(expected_failed.size(), 10u) << "seed choice gives too few failing flaky runs";
  ASSERT_LT(expected_failed.size(), 16u) << "seed choice gives no succeeding flaky run";

  EXPECT_EQ(s.selected, 24);
  EXPECT_EQ(s.failed, static_cast<int>(expected_failed.size()));
  EXPECT_EQ(s.completed, 24 - s.failed);
  EXPECT_EQ(s.abandoned, 0);
  EXPECT_FALSE(s.interrupted);
  EXPECT_EQ(exit_status(s), 3);
  ASSERT_EQ(s.failures.size(), expected_failed.size());

  // Every run has its file; failed ones say so, with error, config and seed.
  int failed_files = 0;
  for (const auto& p : suite.problems)
    for (const auto& o : suite.optimizers)
      for (int run = 0; run < suite.runs; ++run) {
        const fs::path file = run_file_path(dir, p.label, o.label, run);
        ASSERT_TRUE(fs::exists(file)) << file;
        const std::string text = read_text(file);
        const json d = json::parse(text);
        const std::string id = p.label + "/" + o.label + "/" + std::to_string(run);
        EXPECT_EQ(d["seed"], derive_run_seed(suite.master_seed, p.label, o.label, run));
        if (expected_failed.count(id)) {
          ++failed_files;
          EXPECT_EQ(d["status"], "failed") << id;
          EXPECT_FALSE(d.contains("result")) << id;
          EXPECT_FALSE(d.contains("convergence")) << id;
          EXPECT_EQ(text.find("best_value"), std::string::npos) << id;
          EXPECT_EQ(d["optimizer"]["label"], o.label);
          EXPECT_EQ(d["problem"]["options"], p.options);
          EXPECT_EQ(d["budget"]["evaluations"], 400);
          const std::string error = d["error"];
          if (o.label == "flaky")
            EXPECT_EQ(error, "injected optimiser bug: index out of range");
          else
            EXPECT_EQ(error, "an exception not derived from std::exception");
          const auto record = read_run_record(file);
          ASSERT_TRUE(record.has_value()) << id;
          EXPECT_TRUE(record->failed);
          EXPECT_EQ(record->error, error);
        } else {
          EXPECT_EQ(d["status"], "completed") << id;
          EXPECT_EQ(d["result"]["evaluations"], 400) << id;
          EXPECT_TRUE(std::isfinite(d["result"]["best_value"].get<double>())) << id;
        }
      }
  EXPECT_EQ(failed_files, s.failed);

  // The failures are reported in suite order with their messages.
  std::vector<std::string> in_order;
  for (const auto& p : suite.problems)
    for (const auto& o : suite.optimizers)
      for (int run = 0; run < suite.runs; ++run) {
        const std::string id = p.label + "/" + o.label + "/" + std::to_string(run);
        if (expected_failed.count(id))
          in_order.push_back(id + ": " +
                             (o.label == "flaky" ? "injected optimiser bug: index out of range"
                                                 : "an exception not derived from std::exception"));
      }
  EXPECT_EQ(s.failures, in_order);
  const std::string report = failure_report(s);
  EXPECT_EQ(report.rfind(std::to_string(s.failed) + " of 24 runs failed", 0), 0u) << report;
  EXPECT_NE(report.find(in_order.front()), std::string::npos) << report;
  EXPECT_NE(report.find("--resume"), std::string::npos) << report;
  EXPECT_NE(report.find("... and " + std::to_string(s.failed - 10) + " more"), std::string::npos)
      << report;

  // The good optimiser's runs are exactly those of a suite without the bad ones.
  const auto clean = failed_run_dir("clean");
  RunnerOptions only_good = with_bad_optimizers(1);
  only_good.only = {"sphere-3/good", "rastrigin-2/good"};
  run_suite(suite, clean, only_good);
  for (const auto& p : suite.problems)
    for (int run = 0; run < suite.runs; ++run) {
      EXPECT_EQ(comparable_run_file(run_file_path(dir, p.label, "good", run)),
                comparable_run_file(run_file_path(clean, p.label, "good", run)))
          << p.label << "/good/" << run;
    }
}

TEST(FailedRuns, ExportAndReportSkipFailedRuns) {
  const Suite suite = suite_with_bad_optimizers();
  const auto dir = failed_run_dir("report");
  const RunnerSummary s = run_suite(suite, dir, with_bad_optimizers(2));
  ASSERT_GT(s.failed, 0);

  std::size_t failed = 0;
  EXPECT_EQ(export_csv(dir, &failed), static_cast<std::size_t>(s.completed));
  EXPECT_EQ(failed, static_cast<std::size_t>(s.failed));
  const std::string csv = read_text(dir / "runs.csv");
  int rows = -1;  // header
  for (std::size_t at = 0; (at = csv.find('\n', at)) != std::string::npos; ++at) ++rows;
  EXPECT_EQ(rows, s.completed);
  EXPECT_EQ(csv.find("broken"), std::string::npos);
  for (const char* bad : {"nan", "inf", ",,"}) EXPECT_EQ(csv.find(bad), std::string::npos) << bad;

  const json stats = compute_report_stats(dir);
  EXPECT_EQ(stats["run_files"], s.completed);
  ASSERT_EQ(stats["failed_runs"].size(), static_cast<std::size_t>(s.failed));
  std::set<std::string> listed;
  for (const auto& f : stats["failed_runs"]) {
    const std::string id = f["run_id"];
    EXPECT_EQ(f["error"], id.find("/flaky/") != std::string::npos
                              ? "injected optimiser bug: index out of range"
                              : "an exception not derived from std::exception")
        << id;
    listed.insert(id);
  }
  std::set<std::string> reported;
  for (const auto& line : s.failures) reported.insert(line.substr(0, line.find(':')));
  EXPECT_EQ(listed, reported);
  EXPECT_TRUE(stats["incomplete_files"].empty());
  for (const auto& problem : stats["problems"]) {
    // "broken" never completed: it has no statistics at all, not fake ones.
    for (const auto& o : problem["optimizers"]) {
      EXPECT_NE(o["label"], "broken");
      for (const char* key : {"median", "q1", "q3", "mean", "min", "max"})
        EXPECT_TRUE(o[key].is_number() && std::isfinite(o[key].get<double>()))
            << problem["label"] << " " << o["label"] << " " << key;
    }
    for (const auto& pair : problem["pairwise"])
      EXPECT_TRUE(std::isfinite(pair["p"].get<double>()));
  }
  ReportOptions no_plots;
  no_plots.plots = false;
  const auto outcome = write_report(dir, no_plots);
  const std::string md = read_text(outcome.markdown);
  EXPECT_NE(md.find(std::to_string(s.failed) + " failed runs were skipped"), std::string::npos)
      << md.substr(0, 800);
}

TEST(FailedRuns, ResumeRerunsFailedRunsAndKeepsCompletedOnes) {
  const Suite suite = suite_with_bad_optimizers();
  const auto dir = failed_run_dir("resume");
  const RunnerSummary first = run_suite(suite, dir, with_bad_optimizers(2));
  ASSERT_GT(first.failed, 0);

  // Still broken: the failed runs are run (and fail) again, the rest skipped.
  RunnerOptions again = with_bad_optimizers(2);
  again.resume = true;
  const RunnerSummary second = run_suite(suite, dir, again);
  EXPECT_EQ(second.skipped, first.completed);
  EXPECT_EQ(second.failed, first.failed);
  EXPECT_EQ(second.completed, 0);

  // Fixed (the registry's DE for every label): every failed run is replaced
  // by a completed one equal to what a straight run writes.
  RunnerOptions fixed;
  fixed.threads = 2;
  fixed.quiet = true;
  fixed.resume = true;
  const RunnerSummary third = run_suite(suite, dir, fixed);
  EXPECT_EQ(third.skipped, first.completed);
  EXPECT_EQ(third.completed, first.failed);
  EXPECT_EQ(third.failed, 0);
  EXPECT_EQ(exit_status(third), 0);
  EXPECT_TRUE(failure_report(third).empty());

  const auto straight = failed_run_dir("straight");
  run_suite(suite, straight, fixed);
  std::vector<RunRecord> failed;
  const auto records = read_all_run_records(dir, nullptr, &failed);
  EXPECT_EQ(records.size(), 24u);
  EXPECT_TRUE(failed.empty());
  for (const auto& p : suite.problems)
    for (const auto& o : {"flaky", "broken"})
      for (int run = 0; run < suite.runs; ++run) {
        EXPECT_EQ(comparable_run_file(run_file_path(dir, p.label, o, run)),
                  comparable_run_file(run_file_path(straight, p.label, o, run)))
            << p.label << "/" << o << "/" << run;
      }
}

TEST(FailedRuns, RecordRoundTripAndUnknownStatus) {
  RunRecord r;
  r.suite = "s";
  r.problem_label = r.problem_name = "sphere";
  r.optimizer_label = r.optimizer_name = "de";
  r.run = 3;
  r.seed = 99;
  r.failed = true;
  r.error = "boom";
  r.wall_seconds = 0.5;
  json d = run_record_to_json(r);
  const RunRecord back = run_record_from_json(d);
  EXPECT_TRUE(back.failed);
  EXPECT_EQ(back.error, "boom");
  EXPECT_EQ(back.seed, 99u);
  EXPECT_EQ(back.run, 3);
  d["status"] = "half-done";
  try {
    (void)run_record_from_json(d);
    FAIL() << "an unknown status must be rejected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("half-done"), std::string::npos) << e.what();
  }
}

// --- per-evaluation time limit from the suite file ---------------------------

json limited_suite_json() {
  return json::parse(R"({
    "name": "limited", "master_seed": 1, "runs": 1,
    "budget": {"evaluations": 40},
    "problems": [{"label": "big-sphere", "name": "sphere", "options": {"dimension": 20000}}],
    "optimizers": [{"label": "de", "name": "de", "parameters": {"population": 10}}]
  })");
}

TEST(SuiteTimeLimit, ValidatedWithFieldAndValueInTheMessage) {
  for (const auto& [value, fragment] : std::vector<std::pair<json, std::string>>{
           {json(0), "= 0 must be finite and > 0"},
           {json(-2.5), "= -2.5 must be finite and > 0"},
           {json("1"), "must be a number of seconds, got string \"1\""},
           {json(nullptr), "got null"},
           {json(true), "got boolean"}}) {
    json s = limited_suite_json();
    s["max_evaluation_seconds"] = value;
    try {
      (void)parse_suite(s);
      FAIL() << "accepted " << value.dump();
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("suite.max_evaluation_seconds"), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }
  json s = limited_suite_json();
  EXPECT_EQ(parse_suite(s).max_evaluation_seconds, 0.0);
  EXPECT_FALSE(suite_to_json(parse_suite(s)).contains("max_evaluation_seconds"));
  s["max_evaluation_seconds"] = 0.25;
  const Suite suite = parse_suite(s);
  EXPECT_EQ(suite.max_evaluation_seconds, 0.25);
  EXPECT_EQ(suite_to_json(suite)["max_evaluation_seconds"], 0.25);
  EXPECT_EQ(parse_suite(suite_to_json(suite)).max_evaluation_seconds, 0.25);
}

TEST(SuiteTimeLimit, ReachesTheEvaluatorAndIsRecordedInEveryRunFile) {
  // A 20000-dimensional sphere takes microseconds per evaluation, far above
  // a 100 ns limit: every evaluation is a time-limit failure. (DE's
  // population is set to 10: its default, 10 D, would be 200000 x 20000.)
  json s = limited_suite_json();
  s["max_evaluation_seconds"] = 1e-7;
  const auto on = failed_run_dir("limit_on"), off = failed_run_dir("limit_off");
  RunnerOptions o;
  o.quiet = true;
  o.threads = 1;
  ASSERT_EQ(run_suite(parse_suite(s), on, o).completed, 1);
  const json limited = json::parse(read_text(run_file_path(on, "big-sphere", "de", 0)));
  EXPECT_EQ(limited["budget"]["max_evaluation_seconds"], 1e-7);
  EXPECT_EQ(limited["result"]["evaluations"], 40);
  EXPECT_EQ(limited["result"]["failed_evaluations"], 40);
  EXPECT_EQ(limited["result"]["first_failure"].get<std::string>().rfind("time limit", 0), 0u)
      << limited["result"]["first_failure"];
  EXPECT_EQ(json::parse(read_text(on / "suite.json"))["max_evaluation_seconds"], 1e-7);

  ASSERT_EQ(run_suite(parse_suite(limited_suite_json()), off, o).completed, 1);
  const json free = json::parse(read_text(run_file_path(off, "big-sphere", "de", 0)));
  EXPECT_TRUE(free["budget"]["max_evaluation_seconds"].is_null());
  EXPECT_EQ(free["result"]["failed_evaluations"], 0);

  // A different limit is a different experiment: the directory is refused.
  s["max_evaluation_seconds"] = 2e-7;
  RunnerOptions resume = o;
  resume.resume = true;
  EXPECT_THROW(run_suite(parse_suite(s), on, resume), ConfigError);
}

// --- stale temporaries -------------------------------------------------------

// The pid of a process that has exited and been reaped.
long dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(StaleTemporaries, NamePattern) {
  long pid = 0;
  EXPECT_TRUE(is_temporary_name("run-0001.json.1234.7.partial", &pid));
  EXPECT_EQ(pid, 1234);
  EXPECT_TRUE(is_temporary_name("suite.json.99.0.partial"));
  EXPECT_FALSE(is_temporary_name("run-0001.json"));
  EXPECT_FALSE(is_temporary_name("notes.partial"));
  EXPECT_FALSE(is_temporary_name("run.json.12.partial"));     // one number only
  EXPECT_FALSE(is_temporary_name("run.json.12a.3.partial"));  // not a pid
  EXPECT_FALSE(is_temporary_name(".1.2.partial"));            // no target
  EXPECT_FALSE(is_temporary_name("run.json.1.2.partial.bak"));
}

TEST(StaleTemporaries, RunRemovesThoseOfDeadProcessesOnly) {
  const Suite suite = parse_suite(limited_suite_json());
  const auto dir = failed_run_dir("stale");
  RunnerOptions o;
  o.quiet = true;
  o.threads = 1;
  ASSERT_EQ(run_suite(suite, dir, o).completed, 1);
  const fs::path run_dir = run_file_path(dir, "big-sphere", "de", 0).parent_path();
  const long dead = dead_pid();
  const auto plant = [](const fs::path& path) {
    std::ofstream(path) << "{\"half\": ";
    return path;
  };
  const fs::path stale1 = plant(run_dir / ("run-0000.json." + std::to_string(dead) + ".3.partial"));
  const fs::path stale2 = plant(dir / ("suite.json." + std::to_string(dead) + ".0.partial"));
  const fs::path live =
      plant(run_dir / ("run-0005.json." + std::to_string(::getppid()) + ".1.partial"));
  const fs::path other = plant(run_dir / "notes.partial");
  const fs::path odd = plant(run_dir / "run-0000.json.x.1.partial");

  RunnerOptions resume = o;
  resume.resume = true;
  const RunnerSummary s = run_suite(suite, dir, resume);
  EXPECT_EQ(s.stale_temporaries_removed, 2);
  EXPECT_EQ(s.skipped, 1);
  EXPECT_FALSE(fs::exists(stale1));
  EXPECT_FALSE(fs::exists(stale2));
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary must be left alone";
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(odd));
  EXPECT_TRUE(read_run_record(run_file_path(dir, "big-sphere", "de", 0)).has_value());
  // A fresh (non-resume) run cleans up too.
  plant(stale1);
  EXPECT_EQ(run_suite(suite, dir, o).stale_temporaries_removed, 1);
  EXPECT_FALSE(fs::exists(stale1));
}

// --- comma-separated vectors (`optbench evaluate --x`) ------------------------

TEST(NumberList, ParsesEveryItemAndNamesTheBadOne) {
  EXPECT_EQ(parse_number_list("--x", "3,3,3,0,0,0,0,-1.5"),
            (std::vector<double>{3, 3, 3, 0, 0, 0, 0, -1.5}));
  EXPECT_EQ(parse_number_list("--x", "7"), std::vector<double>{7});
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"", "--x: empty list"},
           {"1,,2", "--x[1]: expected a number, got an empty value"},
           {"1,2,", "--x[2]: expected a number, got an empty value"},
           {",", "--x[0]: expected a number"},
           {"1,x", "--x[1]: 'x' is not a decimal number"},
           {"1,nan", "--x[1]: 'nan' is not finite"},
           {"1e400", "--x[0]: '1e400' is out of range"}}) {
    try {
      (void)parse_number_list("--x", text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace optbench
