// Crash safety of `optbench run`: SIGKILL the runner (a child process) at
// random points of a suite, resume, and compare with an uninterrupted run;
// and output directories that cannot be written.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "../../core/rng.hpp"
#include "../../harness/atomic_file.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/text_file.hpp"

namespace optbench::reliability {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// 2 problems x 3 optimisers x 4 runs; long enough (tens of ms per run in
// Release) that kills land inside runs, and inside file writes now and then.
json crash_suite() {
  return json::parse(R"({
    "name": "crash-safety", "master_seed": 2024, "runs": 4,
    "budget": {"evaluations": 60000},
    "problems": [{"name": "sphere", "options": {"dimension": 10}},
                 {"name": "rastrigin", "options": {"dimension": 10}}],
    "optimizers": [{"name": "abc"}, {"name": "de"}, {"name": "pso"}]})");
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("optbench-reliability-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

using optbench::testing::read_text;

// Starts `optbench args...` with stdout/stderr sent to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv;
    std::string exe = OPTBENCH_EXECUTABLE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Run files by relative path, each with wall_seconds removed (the only field
// that may differ between two runs of the same experiment).
std::map<std::string, json> run_files(const fs::path& out, int* partial_files,
                                      std::vector<std::string>* broken) {
  std::map<std::string, json> files;
  if (!fs::exists(out / "runs")) return files;
  for (const auto& entry : fs::recursive_directory_iterator(out / "runs")) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), out).string();
    if (rel.ends_with(temporary_suffix)) {
      if (partial_files) ++*partial_files;
      continue;
    }
    std::string why;
    if (!read_run_record(entry.path(), &why)) {
      if (broken) broken->push_back(rel + ": " + why);
      continue;
    }
    json document = json::parse(read_text(entry.path()));
    if (document.contains("result")) document["result"].erase("wall_seconds");
    files.emplace(rel, std::move(document));
  }
  return files;
}

TEST(CrashSafety, KilledAndResumedSuiteEqualsUninterruptedRun) {
  const fs::path root = fresh_dir("kill");
  const fs::path suite = root / "suite.json";
  write_text(suite, crash_suite().dump(2));

  const fs::path reference = root / "reference";
  const auto start = Clock::now();
  const int ref_status = wait_status(
      spawn({"run", suite.string(), "--out", reference.string(), "--threads", "1", "--quiet"},
            root / "reference.log"));
  const double reference_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(WIFEXITED(ref_status) && WEXITSTATUS(ref_status) == 0)
      << read_text(root / "reference.log");
  const auto expected = run_files(reference, nullptr, nullptr);
  ASSERT_EQ(expected.size(), 24u);

  // Kill points drawn from the project's RNG (fixed seed, so a failure can be
  // replayed), spread over the time a full run takes.
  Rng rng(77);
  const fs::path resumed = root / "resumed";
  int kills_landed = 0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    const double delay = rng.uniform(0.02, 0.6) * reference_seconds;
    const pid_t pid = spawn(
        {"run", suite.string(), "--out", resumed.string(), "--threads", "2", "--quiet", "--resume"},
        root / "resumed.log");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    const int status = wait_status(pid);
    if (WIFSIGNALED(status)) ++kills_landed;
    // After every kill: each run file present is complete, or a temporary.
    std::vector<std::string> broken;
    const auto partial = run_files(resumed, nullptr, &broken);
    EXPECT_TRUE(broken.empty()) << broken.front();
    for (const auto& [path, document] : partial) {
      ASSERT_TRUE(expected.count(path)) << "unexpected file " << path;
      EXPECT_EQ(document, expected.at(path)) << path << " differs after kill " << attempt;
    }
  }
  // Later kills may find the resumed suite already done; at least one must land.
  EXPECT_GE(kills_landed, 1) << "no kill landed before the suite ended";

  const int final_status = wait_status(spawn(
      {"run", suite.string(), "--out", resumed.string(), "--threads", "2", "--quiet", "--resume"},
      root / "final.log"));
  ASSERT_TRUE(WIFEXITED(final_status) && WEXITSTATUS(final_status) == 0)
      << read_text(root / "final.log");
  int partial_files = 0;
  std::vector<std::string> broken;
  const auto actual = run_files(resumed, &partial_files, &broken);
  EXPECT_TRUE(broken.empty());
  ASSERT_EQ(actual.size(), expected.size());
  for (const auto& [path, document] : expected) {
    ASSERT_TRUE(actual.count(path)) << "missing " << path;
    EXPECT_EQ(actual.at(path), document) << path;
  }
  EXPECT_EQ(read_text(resumed / "suite.json"), read_text(reference / "suite.json"));
  // Temporaries left by a kill during a write are ignored by every reader,
  // and the next `optbench run` removes those of dead processes: after
  // the final resume none is left.
  EXPECT_EQ(partial_files, 0) << "stale *.partial files survived the final resume";
  RecordProperty("kills_landed", kills_landed);
  RecordProperty("leftover_partial_files", partial_files);
  std::cout << "kills landed: " << kills_landed << ", leftover *.partial files: " << partial_files
            << ", reference run " << reference_seconds << " s\n";
  fs::remove_all(root);
}

TEST(CrashSafety, OutputPathThroughAFileFailsBeforeAnyRun) {
  const fs::path root = fresh_dir("unwritable");
  const fs::path suite = root / "suite.json";
  write_text(suite, crash_suite().dump(2));
  write_text(root / "not-a-directory", "x");
  const fs::path out = root / "not-a-directory" / "results";
  const int status =
      wait_status(spawn({"run", suite.string(), "--out", out.string(), "--quiet"}, root / "log"));
  const std::string log = read_text(root / "log");
  ASSERT_TRUE(WIFEXITED(status));
  // A configuration error (exit 2), found before any run: no run was
  // computed, so none is reported written (a time limit would say the same
  // less reliably: scheduling can stretch any run).
  EXPECT_EQ(WEXITSTATUS(status), 2) << log;
  EXPECT_NE(log.find("not-a-directory"), std::string::npos) << "error must name the path: " << log;
  EXPECT_EQ(log.find("runs written"), std::string::npos) << log;
  EXPECT_EQ(read_text(root / "not-a-directory"), "x");
  fs::remove_all(root);
}

TEST(CrashSafety, UnwritableRunsFolderFailsAtFirstWriteAndKeepsWhatExists) {
  const fs::path root = fresh_dir("runs-blocked");
  Suite suite = parse_suite(crash_suite());
  suite.termination.max_evaluations = 2000;
  const fs::path out = root / "out";
  fs::create_directories(out);
  write_text(out / "runs", "blocking file");  // runs/ cannot be created
  RunnerOptions options;
  options.quiet = true;
  options.threads = 1;
  try {
    (void)run_suite(suite, out, options);
    ADD_FAILURE() << "run_suite succeeded without a runs folder";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("runs"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(out / "runs"), "blocking file");
  EXPECT_TRUE(fs::exists(out / "suite.json"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace optbench::reliability
