// Problem options naming files in a suite file resolve against the suite
// file's folder (the rule plugins follow), old suites whose paths are
// relative to the working directory still load, and validation builds the
// instance the runner evaluates (each problem and model file once).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/job_list.hpp"
#include "../../harness/suite.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path model_source = fs::path(OPTBENCH_TEST_SOURCE_DIR) / "models" / "mettler-r50.json";

// A fresh folder under GoogleTest's temporary directory.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("optbench_suite_paths_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A one-problem helicopter suite file at `file` whose model option is `model`.
void write_suite(const fs::path& file, const std::string& model) {
  const json suite{
      {"name", "paths"},
      {"master_seed", 1},
      {"runs", 1},
      {"budget", {{"evaluations", 20}}},
      {"problems",
       json::array({{{"label", "h"}, {"name", "helicopter"}, {"options", {{"model", model}}}}})},
      {"optimizers", json::array({{{"label", "de"}, {"name", "de"}}})}};
  std::ofstream(file) << suite.dump(2);
}

TEST(SuitePaths, RelativeModelPathResolvesAgainstTheSuiteFolder) {
  const fs::path dir = fresh_folder("beside");
  fs::create_directories(dir / "models");
  fs::copy_file(model_source, dir / "models" / "r50.json");
  write_suite(dir / "suite.json", "models/r50.json");
  ASSERT_FALSE(fs::exists("models/r50.json"));  // not reachable from the working directory
  const Suite suite = load_suite_file(dir / "suite.json");
  ASSERT_EQ(suite.problems.size(), 1u);
  EXPECT_EQ(suite.problems[0].options.at("model"), "models/r50.json");  // recorded as written
  ASSERT_NE(suite.problems[0].instance, nullptr);
  const json details =
      suite.problems[0].instance->describe(Vector::Zero(suite.problems[0].instance->dimension()));
  EXPECT_EQ(fs::path(details.at("model").at("file").get<std::string>()),
            dir / "models" / "r50.json");
}

TEST(SuitePaths, PathRelativeToTheWorkingDirectoryStillLoads) {
  const fs::path models = fresh_folder("cwd_models");
  fs::copy_file(model_source, models / "r50.json");
  // Deeper than the working directory, so that the path from there does not
  // also reach the model from the suite's folder.
  fs::path suites = fresh_folder("cwd_suites");
  for (const auto& part : fs::current_path()) suites /= "d" + std::to_string(part.string().size());
  fs::create_directories(suites);
  const std::string from_cwd = fs::relative(models / "r50.json", fs::current_path()).string();
  ASSERT_TRUE(fs::path(from_cwd).is_relative());
  write_suite(suites / "suite.json", from_cwd);
  const Suite suite = load_suite_file(suites / "suite.json");
  ASSERT_NE(suite.problems[0].instance, nullptr);
  const json details =
      suite.problems[0].instance->describe(Vector::Zero(suite.problems[0].instance->dimension()));
  EXPECT_EQ(fs::path(details.at("model").at("file").get<std::string>()), fs::path(from_cwd));
}

TEST(SuitePaths, MissingModelNamesTheFieldAndTheResolvedPath) {
  const fs::path dir = fresh_folder("missing");
  write_suite(dir / "suite.json", "no-such-model.json");
  try {
    (void)load_suite_file(dir / "suite.json");
    ADD_FAILURE() << "accepted a suite whose model file does not exist";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("suite.problems[0].options"), std::string::npos) << message;
    EXPECT_NE(message.find((dir / "no-such-model.json").string()), std::string::npos) << message;
  }
}

TEST(SuitePaths, TheRunnerEvaluatesTheInstanceValidationBuilt) {
  const fs::path dir = fresh_folder("once");
  fs::copy_file(model_source, dir / "r50.json");
  write_suite(dir / "suite.json", "r50.json");
  const Suite suite = load_suite_file(dir / "suite.json");
  ASSERT_NE(suite.problems[0].instance, nullptr);
  const SuiteInstances instances(suite);
  EXPECT_EQ(instances.problems[0].get(), suite.problems[0].instance.get());
}

}  // namespace
}  // namespace optbench
