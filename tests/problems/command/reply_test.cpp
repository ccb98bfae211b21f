// read_reply (problems/command/reply.hpp) on hostile reply lines, and every
// kept reply of tests/fuzz/corpus/command_reply replayed through a program
// that sends it: each is read or counted as garbled and penalised, and the
// message is storable as JSON.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../core/errors.hpp"
#include "../../../core/evaluator.hpp"
#include "../../../problems/command/command_problem.hpp"
#include "../../../problems/command/reply.hpp"

namespace {

using namespace optbench;
using namespace optbench::command;
namespace fs = std::filesystem;

std::string refusal(const std::string& line) {
  Eigen::VectorXd values(2);
  try {
    read_reply(line, 1, 2, values);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandReply, ReadsValuesAndNull) {
  Eigen::VectorXd values(2);
  read_reply(R"({"id":7,"f":[0.25,null]})", 7, 2, values);
  EXPECT_EQ(values(0), 0.25);
  EXPECT_TRUE(std::isnan(values(1)));
}

TEST(CommandReply, RefusesWhatTheOtherReadersRefuse) {
  EXPECT_NE(refusal(R"({"id":1,"f":[1,2],"f":[0,0]})").find("duplicate key 'f'"),
            std::string::npos);
  const std::string deep =
      "{\"id\":1,\"f\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_NE(refusal(deep).find("nested deeper than"), std::string::npos);
  EXPECT_NE(refusal(R"({"id":2,"f":[1,2]})").find("command reply.id = 2 for request 1"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"id":1,"f":[1]})").find("command reply.f has 1 values for 2 candidates"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"id":1,"f":["1",2]})")
                .find("command reply.f[0] = \"1\" is neither a number nor null"),
            std::string::npos);
}

TEST(CommandReply, MessagesQuoteBadBytesEscaped) {
  const std::string message = refusal("\xc3\x28 not json \xff");
  EXPECT_NE(message.find("\\xff"), std::string::npos) << message;
  EXPECT_NO_THROW((void)nlohmann::json(message).dump());
}

fs::path corpus_dir() {
  return fs::path(OPTBENCH_TEST_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "command_reply";
}

// Each corpus file as the reply of a program to its first request (id 1,
// two candidates): "valid*" files are read, every other one is garbled.
TEST(CommandReply, CorpusRepliesThroughAProgramAreReadOrGarbled) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(corpus_dir()))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 20u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    CommandOptions o;
    o.command = "read -r hello; read -r request; cat '" + file.string() + "'; printf '\\n'";
    o.dimension = 1;
    o.timeout = 30.0;
    o.max_start_failures = 100;  // every start garbles: still candidates, not a run error
    const CommandProblem problem(o);
    Population xs(1, 2);
    xs << 0.5, -0.5;
    Eigen::VectorXd values(2);
    const bool valid = file.filename().string().rfind("valid", 0) == 0;
    try {
      problem.evaluate_batch(xs, 0, 2, values);
      EXPECT_TRUE(valid) << "accepted";
    } catch (const NumericalError& e) {
      EXPECT_FALSE(valid) << e.what();
      EXPECT_NE(std::string(e.what()).find("garbled"), std::string::npos) << e.what();
      EXPECT_NO_THROW((void)nlohmann::json(std::string(e.what())).dump()) << file;
    }
    EXPECT_EQ(problem.failures().garbled, valid ? 0 : 1);
    // Through the evaluator the candidates are penalised and the run's
    // first failure (stored in the run file) is valid UTF-8.
    Evaluator evaluator(problem, Termination{4, {}, {}}, {}, EvaluatorOptions{false});
    Eigen::VectorXd penalised;
    evaluator.evaluate(xs, penalised);
    const RunResult r = evaluator.finish();
    EXPECT_NO_THROW((void)nlohmann::json(r.first_failure).dump());
  }
}

}  // namespace
