// The command problem against a small external program (sphere_program.py):
// values, batches from the evaluator, determinism against an in-process
// sphere, and each failure kind (crash, hang, garbled reply, null value,
// missing program, restart limit), counted and penalised.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../core/errors.hpp"
#include "../../../core/evaluator.hpp"
#include "../../../core/optimizer.hpp"
#include "../../../optimizers/registry.hpp"
#include "../../../problems/command/command_problem.hpp"
#include "../../../problems/registry.hpp"

namespace {

using namespace optbench;
using namespace optbench::command;

bool have_python() {
  static const bool ok = std::system("command -v python3 > /dev/null 2>&1") == 0;
  return ok;
}

std::string program(const std::string& switches = "") {
  return std::string("python3 ") + OPTBENCH_TEST_SOURCE_DIR +
         "/tests/problems/command/sphere_program.py " + switches;
}

CommandOptions options(const std::string& switches = "", int dimension = 3) {
  CommandOptions o;
  o.command = program(switches);
  o.dimension = dimension;
  o.lower = -1.0;
  o.upper = 1.0;
  o.timeout = 5.0;
  return o;
}

class SphereProblem final : public Problem {
 public:
  explicit SphereProblem(int d) : d_(d) {}
  [[nodiscard]] std::string name() const override { return "sphere"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(d_, -1.0), Vector::Constant(d_, 1.0)};
  }
  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    // The program's order and rounding: each square rounded on its own
    // (volatile keeps the compiler from fusing it into the sum as an FMA).
    double s = 0.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      volatile double square = x(i) * x(i);
      s += square;
    }
    return s;
  }

 private:
  int d_;
};

#define REQUIRE_PYTHON() \
  if (!have_python()) GTEST_SKIP() << "python3 not found"

TEST(CommandProblem, EvaluatesThroughTheProgram) {
  REQUIRE_PYTHON();
  const CommandProblem problem(options());
  const Eigen::Vector3d x(0.1, -0.7, 1.0 / 3.0);
  EXPECT_EQ(problem.evaluate(x), SphereProblem(3).evaluate(x));  // 17-digit round trip
  Population xs(3, 5);
  xs.setRandom();
  Eigen::VectorXd values(5);
  problem.evaluate_batch(xs, 1, 3, values);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(values(i), SphereProblem(3).evaluate(xs.col(i)));
  const auto f = problem.failures();
  EXPECT_EQ(f.starts, 1);
  EXPECT_EQ(f.requests, 2);
  EXPECT_EQ(f.crashed + f.hung + f.garbled, 0);
}

TEST(CommandProblem, OptimiserRunMatchesInProcessProblemBitForBit) {
  REQUIRE_PYTHON();
  auto o = options("", 4);
  o.processes = 2;
  const CommandProblem external(o);
  const SphereProblem internal(4);
  const auto de = optimizer_registry().make("de", nlohmann::json::object());
  const Termination budget{300, {}, {}};
  const RunResult a = optimize(*de, external, budget, 7);
  const RunResult b = optimize(*de, internal, budget, 7);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, 300);
  EXPECT_EQ(a.failed_evaluations, 0);
  EXPECT_LE(external.failures().starts, 2);
}

TEST(CommandProblem, CrashPenalisesOnlyTheGuiltyCandidateAndRestarts) {
  REQUIRE_PYTHON();
  const std::string log = testing::TempDir() + "command_crash_log.txt";
  std::remove(log.c_str());
  const CommandProblem problem(options("--crash-above 0.9 --log " + log));
  Population xs(3, 4);
  xs << 0.1, 0.2, 0.95, 0.3,  // candidate 2 crashes the program
      0.0, 0.0, 0.0, 0.0,     //
      0.5, 0.5, 0.5, 0.5;
  Evaluator evaluator(problem, Termination{100, {}, {}}, {}, EvaluatorOptions{false});
  Eigen::VectorXd values;
  evaluator.evaluate(xs, values);
  EXPECT_EQ(values(0), SphereProblem(3).evaluate(xs.col(0)));
  EXPECT_EQ(values(1), SphereProblem(3).evaluate(xs.col(1)));
  EXPECT_EQ(values(2), problem.failure_value());
  EXPECT_EQ(values(3), SphereProblem(3).evaluate(xs.col(3)));
  EXPECT_EQ(evaluator.failure_counts().exceptions, 1);
  const RunResult r = evaluator.finish();
  EXPECT_NE(r.first_failure.find("crashed"), std::string::npos) << r.first_failure;
  // The batch of three crashed, then its candidates went one by one (one more crash).
  EXPECT_EQ(problem.failures().crashed, 2);
  std::ifstream in(log);
  int starts = 0;
  for (std::string line; std::getline(in, line);) starts += line == "start";
  EXPECT_EQ(starts, problem.failures().starts);
  EXPECT_GE(starts, 3);
}

TEST(CommandProblem, HangIsKilledAtTheTimeLimit) {
  REQUIRE_PYTHON();
  auto o = options("--hang-below -0.9");
  o.timeout = 0.3;
  o.startup_timeout = 120.0;  // python's start on a loaded machine is not the hang
  const CommandProblem problem(o);
  EXPECT_EQ(problem.evaluate(Eigen::Vector3d(0.5, 0.0, 0.0)), 0.25);  // started and answering
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW((void)problem.evaluate(Eigen::Vector3d(-0.95, 0.0, 0.0)), NumericalError);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A time limit is a lower bound on the same (steady) clock; no upper bound
  // on time: the hour-long sleep can only end by the kill, which `hung` counts.
  EXPECT_GE(seconds, 0.3);
  EXPECT_EQ(problem.failures().hung, 1);
  EXPECT_EQ(problem.evaluate(Eigen::Vector3d(0.5, 0.0, 0.0)), 0.25);  // restarted
  EXPECT_EQ(problem.failures().starts, 2);
}

TEST(CommandProblem, GarbledAndWrongIdRepliesAreFailures) {
  REQUIRE_PYTHON();
  const CommandProblem garbled(options("--garble-above 0.5"));
  try {
    (void)garbled.evaluate(Eigen::Vector3d(0.0, 0.9, 0.0));
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_EQ(garbled.failures().garbled, 1);
  EXPECT_EQ(garbled.evaluate(Eigen::Vector3d(0.0, 0.1, 0.0)), 0.1 * 0.1);

  const CommandProblem wrong_id(options("--wrong-id"));
  EXPECT_THROW((void)wrong_id.evaluate(Eigen::Vector3d(0.0, 0.1, 0.0)), NumericalError);
  EXPECT_EQ(wrong_id.failures().garbled, 1);
}

TEST(CommandProblem, NullValueIsCountedAsNotANumber) {
  REQUIRE_PYTHON();
  const CommandProblem problem(options("--null-below -0.5"));
  Population xs(3, 3);
  xs << 0.1, 0.2, 0.3, 0.0, -0.8, 0.0, 0.0, 0.0, 0.0;
  Evaluator evaluator(problem, Termination{10, {}, {}}, {}, EvaluatorOptions{false});
  Eigen::VectorXd values;
  evaluator.evaluate(xs, values);
  EXPECT_EQ(values(1), problem.failure_value());
  EXPECT_EQ(evaluator.failure_counts().not_a_number, 1);
  EXPECT_EQ(problem.failures().crashed + problem.failures().garbled, 0);
  EXPECT_EQ(values(2), 0.3 * 0.3);
}

TEST(CommandProblem, MissingProgramIsAnErrorOfTheRun) {
  CommandOptions o;
  o.command = "/nonexistent/optbench-objective";
  o.dimension = 2;
  const CommandProblem problem(o);
  try {
    (void)problem.evaluate(Eigen::Vector2d(0.0, 0.0));
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/optbench-objective"), std::string::npos)
        << e.what();
  }
  // Later requests fail at once, without starting it again.
  EXPECT_THROW((void)problem.evaluate(Eigen::Vector2d(0.0, 0.0)), RunError);
  EXPECT_EQ(problem.failures().starts, 1);
  EXPECT_EQ(problem.failures().crashed, 1);
  // Through optimize(): the run fails with the error, no penalised best of 1e300.
  const auto de = optimizer_registry().make("de", nlohmann::json::object());
  const CommandProblem fresh(o);
  EXPECT_THROW((void)optimize(*de, fresh, Termination{50, {}, {}}, 1), RunError);
}

TEST(CommandProblem, FailingItsFirstStartsInARowIsAnErrorOfTheRun) {
  CommandOptions o;
  o.command = "exit 3";
  o.dimension = 2;
  o.max_start_failures = 2;
  const CommandProblem problem(o);
  EXPECT_THROW((void)problem.evaluate(Eigen::Vector2d(0.0, 0.0)), NumericalError);
  try {
    (void)problem.evaluate(Eigen::Vector2d(0.0, 0.0));
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("first 2 starts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exited with status 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(problem.failures().starts, 2);
}

TEST(CommandProblem, RestartLimitIsAnErrorOfTheRun) {
  REQUIRE_PYTHON();
  auto o = options("--crash-above 0.5");
  o.max_starts = 3;
  o.max_start_failures = 1;  // not reached: the first start answers
  const CommandProblem problem(o);
  EXPECT_EQ(problem.evaluate(Eigen::Vector3d(0.1, 0.0, 0.0)), 0.1 * 0.1);
  for (int i = 0; i < 3; ++i)  // starts 1, 2, 3 crash on a candidate: penalised
    EXPECT_THROW((void)problem.evaluate(Eigen::Vector3d(0.9, 0.0, 0.0)), NumericalError);
  try {
    (void)problem.evaluate(Eigen::Vector3d(0.1, 0.0, 0.0));
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("max_starts = 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(problem.failures().starts, 3);
  EXPECT_EQ(problem.failures().crashed, 3);
}

TEST(CommandProblem, ConcurrentCallsShareThePool) {
  REQUIRE_PYTHON();
  auto o = options("", 2);
  o.processes = 2;
  const CommandProblem problem(o);
  bool all_ok[4] = {};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      bool ok = true;
      for (int k = 0; k < 10; ++k) {
        const Eigen::Vector2d x(0.01 * t, 0.001 * k);
        ok = ok && problem.evaluate(x) == SphereProblem(2).evaluate(x);
      }
      all_ok[t] = ok;
    });
  for (auto& th : threads) th.join();
  for (bool ok : all_ok) EXPECT_TRUE(ok);
  EXPECT_LE(problem.failures().starts, 2);
  EXPECT_EQ(problem.failures().requests, 40);
}

TEST(CommandProblem, RegistryEntryValidatesOptions) {
  REQUIRE_PYTHON();
  const auto p = problem_registry().make(
      "command",
      nlohmann::json{{"command", program()}, {"dimension", 2}, {"lower", -2.0}, {"upper", 2.0}});
  EXPECT_EQ(p->dimension(), 2);
  EXPECT_EQ(p->bounds().upper(1), 2.0);
  EXPECT_EQ(p->evaluate(Eigen::Vector2d(1.0, 2.0)), 5.0);
  const auto details = p->describe(Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(details.at("f").get<double>(), 1.0);
  EXPECT_EQ(details.at("failures").at("starts").get<int>(), 1);
  EXPECT_THROW((void)problem_registry().make("command", nlohmann::json{{"dimension", 2}}),
               ConfigError);
  EXPECT_THROW((void)problem_registry().make(
                   "command", nlohmann::json{{"command", "x"}, {"lower", 1.0}, {"upper", 0.0}}),
               ConfigError);
}

}  // namespace
