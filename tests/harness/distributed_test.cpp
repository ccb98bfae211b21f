// The parts of the runner that distributed back-ends rely on, in one
// process: job-array shards (a deterministic partition whose shards, written
// into one directory, equal the whole suite), growing a suite with --resume
// (only new jobs run, invalidating changes are refused naming the field),
// the one-writer lock of a results directory, `status` counts, and the
// suite file's plugin list.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/atomic_file.hpp"
#include "../../harness/directory_lock.hpp"
#include "../../harness/job_list.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "../../optimizers/registry.hpp"
#include "tests/support/run_files.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json suite_json(int runs) {
  json s = json::parse(R"({
    "name": "grow", "master_seed": 7,
    "budget": {"evaluations": 300},
    "problems": [{"label": "sphere-3", "name": "sphere", "options": {"dimension": 3}},
                 {"label": "rastrigin-2", "name": "rastrigin", "options": {"dimension": 2}}],
    "optimizers": [{"label": "de", "name": "de", "parameters": {"population": 10}},
                   {"label": "ga", "name": "ga"}]
  })");
  s["runs"] = runs;
  return s;
}

using optbench::testing::ScratchDir;

ScratchDir distributed_dir(const std::string& name) {
  return ScratchDir("optbench_distributed_test_" + name);
}

// Run files without what may differ between executions (wall time, host, rank).
std::map<std::string, json> results_of(const fs::path& dir) {
  return testing::run_files(dir, testing::Volatile::wall_time_and_execution);
}

// Modification times, to prove files were kept, not rewritten.
std::map<std::string, fs::file_time_type> times_of(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "runs"))
    if (entry.is_regular_file())
      out[fs::relative(entry.path(), dir).string()] = entry.last_write_time();
  return out;
}

RunnerOptions quiet_runner(int threads = 2) {
  RunnerOptions o;
  o.threads = threads;
  o.quiet = true;
  return o;
}

TEST(Shards, ParseIsOneBasedAndValidated) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(parse_shard("1000000/1000000").index, 999999);
  // One strict rule: plain decimal numbers, no sign, space or leading zero.
  for (const char* bad : {"0/3", "4/3", "3", "a/3", "1/0", "1/3x", "/3", "1/", "", " 1/3", "1/3 ",
                          "+1/3", "01/03", "1/03", "-1/3", "1 /3", "1/1000001", "1//3"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(Shards, PartitionTheSuiteDeterministically) {
  const Suite suite = parse_suite(suite_json(5));
  const auto all = suite_jobs(suite, {});
  ASSERT_EQ(all.size(), 20u);
  std::multiset<std::size_t> seen;
  for (int i = 0; i < 3; ++i)
    for (const Job& j : shard_jobs(all, Shard{i, 3})) {
      seen.insert(j.order);
      EXPECT_EQ(static_cast<int>(j.order % 3), i);
    }
  EXPECT_EQ(seen.size(), 20u);
  EXPECT_EQ(std::set<std::size_t>(seen.begin(), seen.end()).size(), 20u);  // each job once
  // The same partition however the selection is made (--only keeps positions).
  const auto some = suite_jobs(suite, {"rastrigin-2"});
  for (const Job& j : shard_jobs(some, Shard{1, 3})) EXPECT_EQ(j.order % 3, 1u);
}

TEST(Shards, ThreeShardsIntoOneDirectoryEqualTheWholeSuite) {
  const Suite suite = parse_suite(suite_json(5));
  const auto whole = distributed_dir("whole"), sharded = distributed_dir("sharded");
  EXPECT_EQ(run_suite(suite, whole, quiet_runner()).completed, 20);
  int total = 0;
  for (int i = 0; i < 3; ++i) {
    RunnerOptions o = quiet_runner(1);
    o.shard = Shard{i, 3};
    const auto s = run_suite(suite, sharded, o);
    EXPECT_EQ(s.selected, i == 2 ? 6 : 7);
    total += s.completed;
  }
  EXPECT_EQ(total, 20);
  EXPECT_EQ(results_of(whole), results_of(sharded));
  // A resumed shard has nothing left to do.
  RunnerOptions again = quiet_runner(1);
  again.shard = Shard{0, 3};
  again.resume = true;
  const auto s = run_suite(suite, sharded, again);
  EXPECT_EQ(s.completed, 0);
  EXPECT_EQ(s.skipped, 7);
}

TEST(GrowSuite, MoreRunsAndAnOptimizerRunOnlyTheNewJobs) {
  const auto dir = distributed_dir("grow"), straight = distributed_dir("grow_straight");
  EXPECT_EQ(run_suite(parse_suite(suite_json(5)), dir, quiet_runner()).completed, 20);
  const auto kept = times_of(dir);

  // 5 -> 8 runs: 2 problems x 2 optimisers x 3 new runs.
  RunnerOptions resume = quiet_runner();
  resume.resume = true;
  const auto more_runs = run_suite(parse_suite(suite_json(8)), dir, resume);
  EXPECT_EQ(more_runs.completed, 12);
  EXPECT_EQ(more_runs.skipped, 20);

  // One more optimiser: 2 problems x 8 runs.
  json with_abc = suite_json(8);
  with_abc["optimizers"].push_back(json::parse(R"({"label": "abc", "name": "abc"})"));
  const auto more_optimizers = run_suite(parse_suite(with_abc), dir, resume);
  EXPECT_EQ(more_optimizers.completed, 16);
  EXPECT_EQ(more_optimizers.skipped, 32);

  // Every original file kept as it was, and the result equals a straight run.
  const auto after = times_of(dir);
  for (const auto& [path, time] : kept) EXPECT_EQ(after.at(path), time) << path;
  run_suite(parse_suite(with_abc), straight, quiet_runner());
  EXPECT_EQ(results_of(dir), results_of(straight));
  // suite.json is the grown suite now.
  std::ifstream in(dir / "suite.json");
  EXPECT_EQ(json::parse(in), suite_to_json(parse_suite(with_abc)));
}

TEST(GrowSuite, ChangesThatInvalidateFilesAreRefusedNamingTheField) {
  const auto dir = distributed_dir("refuse");
  run_suite(parse_suite(suite_json(2)), dir, quiet_runner());
  RunnerOptions resume = quiet_runner();
  resume.resume = true;
  const auto refused = [&](json changed, const std::string& field) {
    try {
      run_suite(parse_suite(changed), dir, resume);
      ADD_FAILURE() << "accepted a change of " << field;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  json budget = suite_json(2);
  budget["budget"]["evaluations"] = 400;
  refused(budget, "suite.budget");
  json seed = suite_json(2);
  seed["master_seed"] = 8;
  refused(seed, "suite.master_seed");
  json parameters = suite_json(2);
  parameters["optimizers"][0]["parameters"]["population"] = 12;
  refused(parameters, "suite.optimizers['de'].parameters");
  json options = suite_json(2);
  options["problems"][0]["options"]["dimension"] = 4;
  refused(options, "suite.problems['sphere-3'].options");
  json fewer = suite_json(1);
  refused(fewer, "suite.runs");
  json dropped = suite_json(2);
  dropped["optimizers"].erase(1);
  refused(dropped, "suite.optimizers['ga']");
  // Without --resume even a pure extension is refused (and says --resume).
  try {
    run_suite(parse_suite(suite_json(3)), dir, quiet_runner());
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
}

TEST(GrowSuite, DefaultsWrittenOutChangeNothing) {
  const auto dir = distributed_dir("defaults");
  run_suite(parse_suite(suite_json(2)), dir, quiet_runner());
  const auto before = results_of(dir);
  // ga's parameters as it runs them, every default written out: the same
  // experiment, accepted without --resume, every run's result unchanged.
  json written_out = suite_json(2);
  written_out["optimizers"][1]["parameters"] =
      optimizer_registry().make("ga", json::object())->parameters();
  EXPECT_NO_THROW(run_suite(parse_suite(written_out), dir, quiet_runner()));
  const auto after = results_of(dir);
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [file, record] : before) {
    ASSERT_TRUE(after.contains(file)) << file;
    EXPECT_EQ(after.at(file).at("result"), record.at("result")) << file;
    EXPECT_EQ(after.at(file).at("optimizer").at("effective_parameters"),
              record.at("optimizer").at("effective_parameters"))
        << file;
  }
  // A parameter that differs from the default is still refused.
  json changed = suite_json(2);
  changed["optimizers"][1]["parameters"]["population"] =
      optimizer_registry().make("ga", json::object())->parameters()["population"].get<int>() + 2;
  EXPECT_THROW(run_suite(parse_suite(changed), dir, quiet_runner()), ConfigError);
}

TEST(DirectoryLock, SecondWriterIsRefusedNamingTheHolder) {
  const auto dir = distributed_dir("lock");
  const Suite suite = parse_suite(suite_json(1));
  // The holder is another process (flock is per open file, so a child).
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    DirectoryLock lock(dir, std::nullopt);
    const char ok = 'k';
    (void)!::write(ready[1], &ok, 1);
    ::pause();
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  try {
    run_suite(suite, dir, quiet_runner());
    ADD_FAILURE() << "a second writer ran";
  } catch (const ConfigError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("pid " + std::to_string(child)), std::string::npos) << text;
    EXPECT_NE(text.find("host " + host_name()), std::string::npos) << text;
  }
  RunnerOptions shard = quiet_runner();
  shard.shard = Shard{0, 2};
  EXPECT_THROW(run_suite(suite, dir, shard), ConfigError);
  EXPECT_NE(directory_status(dir, suite).writers.find(std::to_string(child)), std::string::npos);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  // The kernel dropped the dead holder's lock.
  EXPECT_EQ(run_suite(suite, dir, quiet_runner()).completed, 4);
}

TEST(DirectoryLock, ShardsShareTheDirectoryButNotAShardOrAPartition) {
  const auto dir = distributed_dir("shard_lock");
  DirectoryLock one(dir, Shard{0, 3});
  DirectoryLock two(dir, Shard{1, 3});  // another shard of the same partition: fine
  EXPECT_FALSE(one.exclusive());
  // flock conflicts between open files, so these are refused within one process too.
  EXPECT_THROW(DirectoryLock(dir, Shard{0, 3}), ConfigError);
  EXPECT_THROW(DirectoryLock(dir, Shard{0, 4}), ConfigError);
  EXPECT_THROW(DirectoryLock(dir, std::nullopt), ConfigError);
}

TEST(Status, CountsCompleteMissingFailedAndInvalid) {
  const auto dir = distributed_dir("status");
  const Suite suite = parse_suite(suite_json(3));
  RunnerOptions some = quiet_runner();
  some.only = {"sphere-3"};
  run_suite(suite, dir, some);
  // One truncated file, one stale temporary of a dead writer.
  const fs::path victim = run_file_path(dir, "sphere-3", "ga", 1);
  std::ofstream(victim, std::ios::trunc) << "{\"format\": ";
  std::ofstream(run_file_path(dir, "sphere-3", "ga", 2).string() + ".999999999.0.partial") << "{";
  const DirectoryStatus s = directory_status(dir, suite);
  EXPECT_EQ(s.complete, 5);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_EQ(s.missing, 6);
  EXPECT_EQ(s.failed, 0);
  EXPECT_EQ(s.stale_temporaries, 1);
  EXPECT_TRUE(s.writers.empty());
  ASSERT_EQ(s.pairs.size(), 4u);
  EXPECT_EQ(s.pairs[1].problem, "sphere-3");
  EXPECT_EQ(s.pairs[1].optimizer, "ga");
  EXPECT_EQ(s.pairs[1].complete, 2);
  EXPECT_EQ(s.pairs[1].invalid, 1);
  EXPECT_EQ(s.pairs[2].missing, 3);
  ASSERT_EQ(s.incomplete.size(), 7u);
  EXPECT_EQ(s.incomplete[0].rfind("sphere-3/ga/1: invalid", 0), 0u) << s.incomplete[0];
  RunnerOptions resume = quiet_runner();
  resume.resume = true;
  const auto r = run_suite(suite, dir, resume);
  EXPECT_EQ(r.completed, 7);
  const DirectoryStatus done = directory_status(dir, suite);
  EXPECT_EQ(done.complete, 12);
  EXPECT_EQ(done.stale_temporaries, 0);
}

TEST(SuitePlugins, AMissingLibraryIsAConfigErrorNamingTheField) {
  json s = suite_json(1);
  s["plugins"] = json::array({"no-such-plugin.so"});
  try {
    parse_suite(s, fs::temp_directory_path());
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("suite.plugins[0]"), std::string::npos) << text;
    EXPECT_NE(text.find("no-such-plugin.so"), std::string::npos) << text;
  }
  s["plugins"] = json::array({3});
  EXPECT_THROW(parse_suite(s), ConfigError);
  s["plugins"] = "x.so";
  EXPECT_THROW(parse_suite(s), ConfigError);
  // No plugins: the canonical form has no "plugins" key (old directories still match).
  EXPECT_FALSE(suite_to_json(parse_suite(suite_json(1))).contains("plugins"));
}

}  // namespace
}  // namespace optbench
