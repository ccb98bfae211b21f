// Programs that leave children behind: one that forks a `sleep` and exits
// (the child keeps the socket open), one whose child leaves the session with
// setsid, one whose detached child holds nothing of optbench's. The failure
// must be seen as the program's exit (crashed), not wait for the time limits
// (hung), and no child may outlive the problem: checked by the pids the
// scripts write, not by timing.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "../../../core/errors.hpp"
#include "../../../problems/command/command_problem.hpp"

namespace {

using namespace optbench;
using namespace optbench::command;

// Absent, or a zombie (ended; its new parent has not reaped it yet).
bool ended(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!in) return true;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z';
}

// Waits for the end of the process (SIGKILL is delivered asynchronously);
// the bound only keeps a broken build from hanging the test.
bool ends(long pid) {
  for (int i = 0; i < 6000 && !ended(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return ended(pid);
}

long read_pid(const std::string& file) {
  std::ifstream in(file);
  long pid = 0;
  in >> pid;
  return pid;
}

std::string pid_file(const std::string& name) {
  const std::string path = testing::TempDir() + "command_" + name + ".pid";
  std::remove(path.c_str());
  return path;
}

CommandOptions slow_limits(const std::string& command) {
  CommandOptions o;
  o.command = command;
  o.dimension = 1;
  o.timeout = 600.0;  // a hang would take this long: the test expects none
  o.startup_timeout = 600.0;
  o.max_start_failures = 100;
  return o;
}

// The script forks `child` (its pid into the pid file), reads the hello and
// the request, and exits 4 without a reply; the child sleeps with the socket.
void expect_exit_seen_and_child_killed(const std::string& child, const std::string& name) {
  const std::string pids = pid_file(name);
  {
    const CommandProblem problem(
        slow_limits(child + " & echo $! > '" + pids + "'; read -r hello; read -r request; exit 4"));
    try {
      (void)problem.evaluate(Eigen::VectorXd::Zero(1));
      ADD_FAILURE() << "no error";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("exited with status 4"), std::string::npos) << e.what();
    }
    EXPECT_EQ(problem.failures().crashed, 1);
    EXPECT_EQ(problem.failures().hung, 0);
    const long pid = read_pid(pids);
    ASSERT_GT(pid, 0);
    EXPECT_TRUE(ends(pid)) << "child " << pid << " outlived the failed program";
  }
}

TEST(CommandProcesses, ForkedChildHoldingTheSocketIsNotWaitedForAndIsKilled) {
  expect_exit_seen_and_child_killed("sleep 300", "fork");
}

TEST(CommandProcesses, ChildThatLeftTheSessionIsKilled) {
  if (std::system("command -v setsid > /dev/null 2>&1") != 0) GTEST_SKIP() << "no setsid";
  expect_exit_seen_and_child_killed("setsid sleep 300", "setsid");
}

// A working program whose children (one in its group, one that left the
// session and holds nothing of ours) must not outlive the problem.
TEST(CommandProcesses, ChildrenOfAWorkingProgramEndWithTheProblem) {
  if (std::system("command -v setsid > /dev/null 2>&1") != 0) GTEST_SKIP() << "no setsid";
  const std::string in_group = pid_file("in_group"), detached = pid_file("detached");
  const std::string answer =
      "read -r hello; while read -r request; do "
      "id=${request#*\\\"id\\\":}; id=${id%%,*}; printf '{\"id\":%s,\"f\":[1.5]}\\n' \"$id\"; done";
  {
    const CommandProblem problem(slow_limits("sleep 300 & echo $! > '" + in_group +
                                             "'; setsid sleep 300 < /dev/null > /dev/null 2>&1 & "
                                             "echo $! > '" +
                                             detached + "'; " + answer));
    EXPECT_EQ(problem.evaluate(Eigen::VectorXd::Zero(1)), 1.5);
    EXPECT_EQ(problem.evaluate(Eigen::VectorXd::Ones(1)), 1.5);
    EXPECT_EQ(problem.failures().starts, 1);
    EXPECT_FALSE(ended(read_pid(in_group)));
  }
  EXPECT_TRUE(ends(read_pid(in_group)));
  EXPECT_TRUE(ends(read_pid(detached)));
}

// A hang is killed with the child the program detached (another session,
// nothing of ours held), found while the program still lived.
TEST(CommandProcesses, HangKillsTheDetachedChildToo) {
  if (std::system("command -v setsid > /dev/null 2>&1") != 0) GTEST_SKIP() << "no setsid";
  const std::string detached = pid_file("hang_detached");
  auto o = slow_limits("setsid sleep 300 < /dev/null > /dev/null 2>&1 & echo $! > '" + detached +
                       "'; read -r hello; read -r request; sleep 300");
  o.timeout = 0.2;
  o.startup_timeout = 0.0;
  const CommandProblem problem(o);
  EXPECT_THROW((void)problem.evaluate(Eigen::VectorXd::Zero(1)), NumericalError);
  EXPECT_EQ(problem.failures().hung, 1);
  EXPECT_TRUE(ends(read_pid(detached)));
}

}  // namespace
