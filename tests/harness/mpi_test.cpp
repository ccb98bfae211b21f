// The MPI back-end, end to end: the tests start `mpirun` themselves (with
// Open MPI's run-as-root permission set for the child only, since CI runs as
// root) on a small suite and compare with a single-process run:
// - 3 ranks (oversubscribed on 2 cores) write files identical to one process;
// - a worker rank killed (SIGKILL) mid-suite, or the whole mpirun stopped
//   with SIGTERM: nothing written is lost or truncated, `optbench status`
//   reports the missing runs, `--resume` (without MPI, or with 2 ranks)
//   completes exactly those, and the directory then equals one straight run
//   with no *.partial left;
// - three `--shard I/3` processes running at the same time into one
//   directory give the whole suite.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/run_files.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string optbench = OPTBENCH_BIN;
const std::string mpirun = OPTBENCH_MPIRUN;

fs::path work_dir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("optbench_mpi_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// 2 problems x 2 optimisers x 6 runs; a helicopter run of 20000 evaluations
// takes about half a second (25 us per evaluation), so a kill after the
// first files lands mid-suite even on a fast idle machine (the sphere runs
// are instant). At 6000 evaluations the suite often ended before SIGTERM.
fs::path suite_file() {
  const fs::path path = work_dir() / "suite.json";
  if (!fs::exists(path)) {
    std::ofstream(path) << R"({
      "name": "mpi-test", "master_seed": 11, "runs": 6,
      "budget": {"evaluations": 20000},
      "problems": [{"label": "helicopter", "name": "helicopter"},
                   {"label": "sphere-5", "name": "sphere", "options": {"dimension": 5}}],
      "optimizers": [{"label": "de", "name": "de"}, {"label": "ga", "name": "ga"}]
    })";
  }
  return path;
}
constexpr int total_runs = 24;

using optbench::testing::read_text;

// Runs a command line (through /bin/sh), returns its exit status; output to `log`.
int shell(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string mpi_command(int ranks, const std::string& args) {
  return "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
         "OMPI_MCA_rmaps_base_oversubscribe=1 " +
         mpirun + " --oversubscribe -np " + std::to_string(ranks) + " " + optbench + " " + args;
}

// Starts `mpirun ... optbench run` in the background; returns its pid.
pid_t start_mpirun(int ranks, const fs::path& out, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const std::string command = "exec " +
                                mpi_command(ranks, "run '" + suite_file().string() + "' --out '" +
                                                       out.string() + "' --threads 1") +
                                " > '" + log.string() + "' 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::size_t run_files(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code error;
  if (!fs::exists(dir / "runs")) return 0;
  for (auto it = fs::recursive_directory_iterator(dir / "runs", error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error))
    if (it->path().extension() == ".json") ++n;
  return n;
}

std::size_t partial_files(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().string().ends_with(".partial")) ++n;
  return n;
}

// Waits until `dir` holds at least `n` run files (false after 120 s).
bool wait_for_files(const fs::path& dir, std::size_t n) {
  for (int i = 0; i < 60000; ++i) {
    if (run_files(dir) >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// The pid of the child of `root` (mpirun) with OMPI_COMM_WORLD_RANK=rank.
pid_t find_rank(pid_t root, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string env = read_text(entry.path() / "environ");
    bool has = false;
    for (std::size_t at = 0; at < env.size();) {
      const std::size_t end = env.find('\0', at);
      if (env.compare(at, (end == std::string::npos ? env.size() : end) - at, wanted) == 0)
        has = true;
      if (end == std::string::npos) break;
      at = end + 1;
    }
    if (!has) continue;
    // A child of this test's mpirun (mpirun forks the local ranks itself).
    const std::string stat = read_text(entry.path() / "stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 1));
    std::string state;
    long parent = 0;
    fields >> state >> parent;
    if (parent == static_cast<long>(root)) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

// Run files without what may differ (wall time, host, rank).
std::map<std::string, json> results_of(const fs::path& dir) {
  return optbench::testing::run_files(dir, optbench::testing::Volatile::wall_time_and_execution);
}

const std::map<std::string, json>& reference() {
  static const std::map<std::string, json> ref = [] {
    const fs::path dir = work_dir() / "reference";
    const int code = shell(optbench + " run '" + suite_file().string() + "' --out '" +
                               dir.string() + "' --threads 2 --quiet",
                           work_dir() / "reference.log");
    EXPECT_EQ(code, 0) << read_text(work_dir() / "reference.log");
    return results_of(dir);
  }();
  return ref;
}

TEST(Mpi, ThreeRanksWriteTheFilesOfOneProcess) {
  ASSERT_EQ(reference().size(), static_cast<std::size_t>(total_runs));
  const fs::path out = work_dir() / "three";
  const fs::path log = work_dir() / "three.log";
  const int code = shell(mpi_command(3, "run '" + suite_file().string() + "' --out '" +
                                            out.string() + "' --threads 1"),
                         log);
  const std::string text = read_text(log);
  ASSERT_EQ(code, 0) << text;
  EXPECT_EQ(results_of(out), reference());
  // Records came from the workers and rank 0 wrote them; one summary, from rank 0.
  std::set<int> ranks;
  for (const auto& entry : fs::recursive_directory_iterator(out / "runs"))
    if (entry.is_regular_file())
      ranks.insert(json::parse(read_text(entry.path()))["execution"]["rank"].get<int>());
  EXPECT_TRUE(ranks.count(1) && ranks.count(2)) << "every run on rank 0?";
  std::size_t summaries = 0;
  for (std::size_t at = text.find("runs written"); at != std::string::npos;
       at = text.find("runs written", at + 1))
    ++summaries;
  EXPECT_EQ(summaries, 1u) << text;
  EXPECT_NE(text.find("3 MPI ranks"), std::string::npos) << text;
}

TEST(Mpi, KilledWorkerThenResumeWithoutMpi) {
  ASSERT_EQ(reference().size(), static_cast<std::size_t>(total_runs));
  const fs::path out = work_dir() / "killed";
  const pid_t group = start_mpirun(3, out, work_dir() / "killed.log");
  ASSERT_TRUE(wait_for_files(out, 3)) << read_text(work_dir() / "killed.log");
  const pid_t worker = find_rank(group, 1);
  ASSERT_GT(worker, 0) << "rank 1 not found";
  ::kill(worker, SIGKILL);
  const int code = wait_exit(group);
  EXPECT_NE(code, 0) << read_text(work_dir() / "killed.log");
  const std::size_t written = run_files(out);
  ASSERT_LT(written, static_cast<std::size_t>(total_runs)) << "the suite ended before the kill";
  // Nothing written is truncated: every file is one of the reference's.
  for (const auto& [path, record] : results_of(out))
    EXPECT_EQ(record, reference().at(path)) << path;

  // status reports the missing runs before the resume.
  const fs::path status_log = work_dir() / "killed_status.log";
  EXPECT_EQ(shell(optbench + " status '" + out.string() + "'", status_log), 1);
  const std::string status = read_text(status_log);
  const std::string totals = "total";
  const auto line = status.find("\n" + totals);
  ASSERT_NE(line, std::string::npos) << status;
  std::istringstream row(status.substr(line + 1 + totals.size()));
  int complete = 0, missing = 0, failed = 0, invalid = 0;
  row >> complete >> missing >> failed >> invalid;
  EXPECT_EQ(complete, static_cast<int>(written)) << status;
  EXPECT_EQ(missing, total_runs - static_cast<int>(written)) << status;
  EXPECT_EQ(failed + invalid, 0) << status;

  const fs::path resume_log = work_dir() / "killed_resume.log";
  ASSERT_EQ(shell(optbench + " run '" + suite_file().string() + "' --out '" + out.string() +
                      "' --resume --threads 2",
                  resume_log),
            0)
      << read_text(resume_log);
  EXPECT_NE(read_text(resume_log)
                .find(std::to_string(total_runs - written) + " runs written, " +
                      std::to_string(written) + " already complete"),
            std::string::npos)
      << read_text(resume_log);
  EXPECT_EQ(results_of(out), reference());
  EXPECT_EQ(partial_files(out), 0u);
  EXPECT_EQ(shell(optbench + " status '" + out.string() + "'", status_log), 0)
      << read_text(status_log);
}

TEST(Mpi, SigtermStopsCleanlyThenResumeWithTwoRanks) {
  ASSERT_EQ(reference().size(), static_cast<std::size_t>(total_runs));
  const fs::path out = work_dir() / "sigterm";
  const fs::path log = work_dir() / "sigterm.log";
  const pid_t group = start_mpirun(3, out, log);
  ASSERT_TRUE(wait_for_files(out, 3)) << read_text(log);
  ::kill(group, SIGTERM);  // mpirun forwards it to every rank
  const int code = wait_exit(group);
  EXPECT_NE(code, 0) << read_text(log);
  const std::size_t written = run_files(out);
  ASSERT_LT(written, static_cast<std::size_t>(total_runs)) << "the suite ended before SIGTERM";
  // (A temporary may be left only if mpirun's SIGKILL, sent a moment after
  // its SIGTERM, caught rank 0 inside a write; the resume removes it.)
  for (const auto& [path, record] : results_of(out))
    EXPECT_EQ(record, reference().at(path)) << path;

  const fs::path resume_log = work_dir() / "sigterm_resume.log";
  ASSERT_EQ(shell(mpi_command(2, "run '" + suite_file().string() + "' --out '" + out.string() +
                                     "' --resume --threads 1"),
                  resume_log),
            0)
      << read_text(resume_log);
  EXPECT_EQ(results_of(out), reference());
  EXPECT_EQ(partial_files(out), 0u);
}

TEST(Shards, ThreeConcurrentShardProcessesGiveTheWholeSuite) {
  ASSERT_EQ(reference().size(), static_cast<std::size_t>(total_runs));
  const fs::path out = work_dir() / "shards";
  std::vector<pid_t> shards;
  for (int i = 1; i <= 3; ++i) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string command =
          "exec " + optbench + " run '" + suite_file().string() + "' --out '" + out.string() +
          "' --threads 1 --quiet --shard " + std::to_string(i) + "/3 > '" +
          (work_dir() / ("shard" + std::to_string(i) + ".log")).string() + "' 2>&1";
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    shards.push_back(pid);
  }
  for (std::size_t i = 0; i < shards.size(); ++i)
    EXPECT_EQ(wait_exit(shards[i]), 0)
        << read_text(work_dir() / ("shard" + std::to_string(i + 1) + ".log"));
  EXPECT_EQ(results_of(out), reference());
}

}  // namespace
