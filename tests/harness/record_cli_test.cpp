// `optbench optimize --out FILE` writes a run file in the record format of
// `optbench run` (read back by the record reader, controller block included
// for control problems), checks the path before the work, and `run
// --threads` out of range is a short usage error. Starts the optbench
// executable.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../harness/json_io.hpp"
#include "../../harness/run_record.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string optbench_bin = OPTBENCH_BIN;

// A fresh folder under the temporary directory, removed with its contents
// when the test ends (also when an assertion returned early).
struct TempDir {
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("optbench_record_cli_test_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path / name; }
  fs::path path;
};

std::string read_output(const fs::path& path) { return read_text_file("test output", path); }

// Runs optbench with `args` (shell words); stdout and stderr to files.
int optbench(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string command =
      "'" + optbench_bin + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(OptimizeOut, WritesARunFileTheRecordReaderReads) {
  const TempDir dir("sphere");
  const fs::path file = dir / "run.json";
  ASSERT_EQ(optbench("optimize --problem sphere --problem-options '{\"dimension\": 3}' "
                     "--optimizer de --params '{\"F\": 0.6}' --budget 300 --seed 9 --out '" +
                         file.string() + "'",
                     dir / "stdout", dir / "stderr"),
            0)
      << read_output(dir / "stderr");
  const json printed = json::parse(read_output(dir / "stdout"));
  std::string why;
  const auto record = read_run_record(file, &why);
  ASSERT_TRUE(record) << why;
  EXPECT_FALSE(record->failed);
  EXPECT_EQ(record->problem_name, "sphere");
  EXPECT_EQ(record->problem_options, json({{"dimension", 3}}));
  EXPECT_EQ(record->optimizer_name, "de");
  EXPECT_EQ(record->optimizer_parameters, json({{"F", 0.6}}));
  EXPECT_EQ(record->optimizer_effective, printed.at("parameters"));
  EXPECT_EQ(record->seed, 9u);
  EXPECT_EQ(record->budget_evaluations, 300);
  EXPECT_EQ(record->result.evaluations, 300);
  EXPECT_EQ(record->trace.evaluations.back(), 300);
  // The printed result and the file's are one serialisation of one RunResult.
  EXPECT_EQ(printed.at("best_value"), record->result.best_value);
  EXPECT_EQ(printed.at("best_x"), json(as_std_vector(record->result.best_x)));
  EXPECT_EQ(printed.at("failure_counts"), run_result_to_json(record->result).at("failure_counts"));
  EXPECT_EQ(printed.at("run_file"), file.string());
  EXPECT_TRUE(record->controller.is_null());
  EXPECT_FALSE(record->budget_target);
}

TEST(OptimizeOut, KnownOptimumGivesFOptAndPrecisionInTheOutputAndTheFile) {
  const TempDir dir("bbob");
  const fs::path file = dir / "run.json";
  ASSERT_EQ(optbench("optimize --problem bbob --problem-options "
                     "'{\"function\": 3, \"instance\": 2, \"dimension\": 2}' --optimizer de "
                     "--budget 200 --seed 5 --out '" +
                         file.string() + "'",
                     dir / "stdout", dir / "stderr"),
            0)
      << read_output(dir / "stderr");
  const json printed = json::parse(read_output(dir / "stdout"));
  const json document = json::parse(read_output(file));
  const json& result = document.at("result");
  ASSERT_TRUE(printed.contains("f_opt")) << printed.dump();
  ASSERT_TRUE(result.contains("f_opt")) << result.dump();
  // BBOB's f_opt is instance-dependent and nonzero, so precision differs from best_value.
  EXPECT_NE(result.at("f_opt").get<double>(), 0.0);
  EXPECT_EQ(printed.at("f_opt"), result.at("f_opt"));
  EXPECT_EQ(result.at("precision").get<double>(),
            result.at("best_value").get<double>() - result.at("f_opt").get<double>());
  EXPECT_EQ(printed.at("precision"), result.at("precision"));
  const auto record = read_run_record(file);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->f_opt, result.at("f_opt").get<double>());
  // The helicopter's optimum is unknown: neither field.
  ASSERT_EQ(optbench("optimize --problem helicopter --optimizer pso --budget 20 --seed 4",
                     dir / "stdout", dir / "stderr"),
            0)
      << read_output(dir / "stderr");
  const json heli = json::parse(read_output(dir / "stdout"));
  EXPECT_FALSE(heli.contains("f_opt"));
  EXPECT_FALSE(heli.contains("precision"));
}

TEST(OptimizeOut, ControlProblemsGetTheControllerAndTheTarget) {
  const TempDir dir("heli");
  const fs::path file = dir / "heli.json";
  ASSERT_EQ(optbench("optimize --problem helicopter --optimizer pso --budget 200 --seed 4 "
                     "--target 0.5 --out '" +
                         file.string() + "'",
                     dir / "stdout", dir / "stderr"),
            0)
      << read_output(dir / "stderr");
  const auto record = read_run_record(file);
  ASSERT_TRUE(record);
  ASSERT_TRUE(record->controller.is_object());
  EXPECT_TRUE(record->controller.contains("K"));
  EXPECT_TRUE(record->controller.contains("outcome"));
  EXPECT_EQ(record->controller.at("z"), json(as_std_vector(record->result.best_x)));
  EXPECT_EQ(record->budget_target, 0.5);
}

TEST(OptimizeOut, ABadPathFailsBeforeTheWork) {
  const TempDir dir("badpath");
  // 10^12 evaluations would take hours: the check must come first.
  EXPECT_EQ(optbench("optimize --budget 1000000000000 --out /nonexistent-optbench-dir/x.json",
                     dir / "stdout", dir / "stderr"),
            2);
  const std::string err = read_output(dir / "stderr");
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  EXPECT_NE(err.find("/nonexistent-optbench-dir"), std::string::npos) << err;
  EXPECT_EQ(read_output(dir / "stdout"), "");
}

TEST(RunThreads, OutOfRangeIsAShortUsageError) {
  const TempDir dir("threads");
  std::ofstream(dir / "suite.json") << R"({"name": "t", "master_seed": 1, "runs": 1,
    "budget": {"evaluations": 20}, "problems": [{"name": "sphere"}],
    "optimizers": [{"name": "de"}]})";
  for (const char* value : {"-1", "100000"}) {
    EXPECT_EQ(optbench("run '" + (dir / "suite.json").string() + "' --out '" +
                           (dir / "out").string() + "' --threads " + value,
                       dir / "stdout", dir / "stderr"),
              2)
        << value;
    const std::string err = read_output(dir / "stderr");
    EXPECT_NE(err.find("--threads"), std::string::npos) << err;
    EXPECT_NE(err.find("4096"), std::string::npos) << err;
    EXPECT_FALSE(std::regex_search(err, std::regex("[0-9]{12}"))) << err;
    EXPECT_LT(err.size(), 300u) << err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace optbench
