// Suite validation: every kind of bad suite is a ConfigError naming the field.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/suite.hpp"

namespace optbench {
namespace {

using nlohmann::json;

json good_suite() {
  return json::parse(R"({
    "name": "t", "master_seed": 1, "runs": 2,
    "budget": {"evaluations": 100},
    "targets": [1.0],
    "problems": [{"label": "sphere-3", "name": "sphere", "options": {"dimension": 3}}],
    "optimizers": [{"label": "abc", "name": "abc", "parameters": {"colony": 10}},
                   {"label": "de-best", "name": "de", "parameters": {"strategy": "best1bin"}}]
  })");
}

// Expects a ConfigError whose message contains `needle`.
void expect_error(const json& suite, const std::string& needle) {
  try {
    (void)parse_suite(suite);
    ADD_FAILURE() << "accepted a bad suite; expected an error mentioning " << needle;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << needle;
  }
}

TEST(Suite, GoodSuiteParses) {
  const Suite s = parse_suite(good_suite());
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.termination.max_evaluations, 100);
  ASSERT_EQ(s.optimizers.size(), 2u);
  EXPECT_EQ(s.optimizers[1].label, "de-best");
  EXPECT_EQ(s.problems[0].targets, std::vector<double>{1.0});
  // Round trip through the canonical form.
  EXPECT_EQ(suite_to_json(parse_suite(suite_to_json(s))), suite_to_json(s));
}

// One field of good_suite() set to a bad value, and what the ConfigError
// must say about it.
struct BadField {
  const char* at;  // JSON pointer into good_suite()
  json value;
  const char* message;
};

void expect_errors(const std::vector<BadField>& cases) {
  for (const BadField& c : cases) {
    json s = good_suite();
    s[json::json_pointer(c.at)] = c.value;
    expect_error(s, c.message);
  }
}

TEST(Suite, UnknownKeys) {
  expect_errors({
      {"/seeds", 3, "suite: unknown key 'seeds'"},
      {"/budget/evals", 3, "suite.budget: unknown key 'evals'"},
      {"/problems/0/dim", 3, "suite.problems[0]: unknown key 'dim'"},
      {"/targets", {1.0, "x"}, "suite.targets[1] must be a number"},
      {"/optimizers/0/parameters/colony", "many",
       "suite.optimizers[0].parameters.colony must be a number"},
      {"/name", 5, "suite.name must be a string"},
  });
}

TEST(Suite, ImpossibleValues) {
  expect_errors({
      {"/runs", 0, "suite.runs = 0 is out of range"},
      {"/budget/evaluations", 0, "suite.budget.evaluations = 0 is out of range"},
      {"/budget/iterations", -5, "suite.budget.iterations = -5 is out of range"},
      {"/problems", json::array(), "suite.problems must be a non-empty array"},
      {"/targets", {1.0, 1.0}, "suite.targets contains a repeated value"},
  });
}

TEST(Suite, RegistryValidation) {
  expect_errors({
      {"/problems/0/name", "spheer", "suite.problems[0].name: unknown problem 'spheer'"},
      {"/optimizers/1/name", "no-such-optimizer",
       "suite.optimizers[1].name: unknown optimizer 'no-such-optimizer'"},
      {"/problems/0/options/dimension", 0,
       "suite.problems[0].options.dimension = 0 is out of range"},
      {"/optimizers/1/parameters/colony", 10,
       "suite.optimizers[1].parameters: unknown parameter 'colony'"},
      // valid range, but ABC needs it even
      {"/optimizers/0/parameters/colony", 11,
       "suite.optimizers[0].parameters: abc.colony = 11 must be even"},
      {"/optimizers/1/parameters/strategy", "best2",
       "suite.optimizers[1].parameters.strategy = 'best2' is not one of"},
  });
}

TEST(Suite, Labels) {
  expect_errors({
      {"/optimizers/1/label", "abc", "suite.optimizers[1].label = 'abc' is used twice"},
      {"/problems/0/label", "a/b", "suite.problems[0].label = 'a/b' is not a valid label"},
  });
  auto s = good_suite();
  s["problems"].push_back(s["problems"][0]);
  expect_error(s, "suite.problems[1].label = 'sphere-3' is used twice");
  // Without a label, the registry name is the label.
  s = good_suite();
  s["problems"][0].erase("label");
  EXPECT_EQ(parse_suite(s).problems[0].label, "sphere");
}

TEST(Suite, Files) {
  const auto dir = std::filesystem::temp_directory_path() / "optbench_suite_test";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "broken.json") << "{\"name\": \"x\","; }
  try {
    (void)load_suite_file(dir / "broken.json");
    ADD_FAILURE() << "accepted broken JSON";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)load_suite_file(dir / "absent.json"), ConfigError);
  std::filesystem::remove_all(dir);
}

TEST(Suite, ShippedSuitesAreValidOrWaitForTheirProblem) {
  // Every suite under suites/ must validate; a suite naming a problem that is
  // not registered in this build (helicopter, while it is being written) may
  // only fail with "unknown problem".
  const char* source = std::getenv("OPTBENCH_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  int checked = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(source) / "suites")) {
    if (entry.path().extension() != ".json") continue;
    ++checked;
    try {
      (void)load_suite_file(entry.path());
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown problem"), std::string::npos)
          << entry.path() << ": " << e.what();
    }
  }
  EXPECT_GE(checked, 4);
}

// A problem entry with a "grid" expands into one problem per combination;
// budgets may be per dimension; targets may be precisions f - f_opt.
json grid_suite() {
  return json::parse(R"({
    "name": "g", "master_seed": 1, "runs": 1,
    "budget": {"evaluations_per_dimension": 100},
    "target_precisions": [100, 1e-8],
    "problems": [{"label": "f{function}-i{instance}-d{dimension}", "name": "bbob",
                  "grid": {"function": [1, 24], "instance": [1, 2, 3], "dimension": [2, 5]}},
                 {"label": "sphere-3", "name": "sphere", "options": {"dimension": 3},
                  "evaluations": 50}],
    "optimizers": [{"label": "de", "name": "de"}]
  })");
}

TEST(SuiteGrid, ExpandsIntoEveryCombination) {
  const Suite s = parse_suite(grid_suite());
  ASSERT_EQ(s.problems.size(), 2u * 3u * 2u + 1u);
  // Keys in alphabetical order (dimension, function, instance), the last fastest.
  EXPECT_EQ(s.problems[0].label, "f1-i1-d2");
  EXPECT_EQ(s.problems[1].label, "f1-i2-d2");
  EXPECT_EQ(s.problems[3].label, "f24-i1-d2");
  EXPECT_EQ(s.problems[6].label, "f1-i1-d5");
  EXPECT_EQ(s.problems[6].options,
            json::parse(R"({"dimension": 5, "function": 1, "instance": 1})"));
  EXPECT_EQ(s.problems[12].label, "sphere-3");
  // Budgets: 100 per variable, the sphere's own 50.
  EXPECT_EQ(s.evaluations_per_dimension, 100);
  EXPECT_EQ(s.problems[0].max_evaluations, 200);
  EXPECT_EQ(s.problems[6].max_evaluations, 500);
  EXPECT_EQ(s.problems[6].dimension, 5);
  EXPECT_EQ(s.problems[12].max_evaluations, 50);
  EXPECT_EQ(problem_termination(s, s.problems[6]).max_evaluations, 500);
  // Targets f_opt + precision, largest first (bbob f1 instance 1: f_opt = 79.48).
  ASSERT_EQ(s.problems[0].targets.size(), 2u);
  EXPECT_DOUBLE_EQ(s.problems[0].targets[0], 79.48 + 100.0);
  EXPECT_DOUBLE_EQ(s.problems[0].targets[1], 79.48 + 1e-8);
  EXPECT_EQ(s.problems[12].targets, (std::vector<double>{100.0, 1e-8}));  // sphere: f_opt 0
  // The canonical form parses back to itself.
  const json canonical = suite_to_json(s);
  EXPECT_TRUE(canonical["budget"]["evaluations"].is_null());
  EXPECT_EQ(canonical["budget"]["evaluations_per_dimension"], 100);
  EXPECT_EQ(canonical["problems"][6]["evaluations"], 500);
  EXPECT_EQ(suite_to_json(parse_suite(canonical)), canonical);
}

TEST(SuiteGrid, FixedBudgetSuitesKeepTheirCanonicalForm) {
  const Suite s = parse_suite(good_suite());
  EXPECT_EQ(s.problems[0].max_evaluations, 100);
  EXPECT_FALSE(suite_to_json(s)["problems"][0].contains("evaluations"));
  EXPECT_EQ(suite_to_json(s)["budget"], json::parse(R"({"evaluations": 100})"));
}

TEST(SuiteGrid, LabelsWithoutPlaceholdersGetKeyValueSuffixes) {
  auto s = grid_suite();
  s["problems"][0]["label"] = "bbob";
  const Suite parsed = parse_suite(s);
  EXPECT_EQ(parsed.problems[0].label, "bbob-dimension2-function1-instance1");
  s["problems"][0].erase("label");
  EXPECT_EQ(parse_suite(s).problems[0].label, "bbob-dimension2-function1-instance1");
}

TEST(SuiteGrid, BadGridsBudgetsAndPrecisions) {
  auto s = grid_suite();
  s["problems"][0]["grid"]["function"] = json::array();
  expect_error(s, "suite.problems[0].grid.function must be a non-empty array");
  s = grid_suite();
  s["problems"][0]["grid"]["function"] = 3;
  expect_error(s, "suite.problems[0].grid.function must be a non-empty array");
  s = grid_suite();
  s["problems"][0]["grid"]["function"] = json::parse("[1, [2]]");
  expect_error(s, "suite.problems[0].grid.function[1] must be a number");
  s = grid_suite();
  s["problems"][0]["grid"] = json::object();
  expect_error(s, "suite.problems[0].grid must name at least one option");
  s = grid_suite();
  s["problems"][0]["options"] = {{"function", 3}};
  expect_error(s, "given both in options and in grid");
  s = grid_suite();
  s["problems"][0]["grid"]["function"] = {1, 25};
  expect_error(s, "function");
  expect_error(s, "suite.problems[0] {\"dimension\":2,\"function\":25,\"instance\":1}.options");
  s = grid_suite();
  s["problems"][0]["label"] = "same";
  s["problems"][0]["grid"] = {{"function", {1}}, {"instance", {1}}, {"dimension", {2}}};
  s["problems"][1]["label"] = "same-dimension2-function1-instance1";
  expect_error(s, "is used twice");
  s = grid_suite();
  s["problems"][0]["label"] = "f{function}-{nokey}";
  expect_error(s, "not a valid label");
  s = grid_suite();
  s["budget"]["evaluations"] = 10;
  expect_error(s, "not both");
  s = grid_suite();
  s["budget"]["evaluations_per_dimension"] = 0;
  expect_error(s, "suite.budget.evaluations_per_dimension = 0 is out of range");
  s = grid_suite();
  s["budget"].erase("evaluations_per_dimension");
  expect_error(s, "suite.budget.evaluations is required");
  s = grid_suite();
  s["problems"][1]["evaluations"] = 0;
  expect_error(s, "suite.problems[1].evaluations = 0 is out of range");
  s = grid_suite();
  s["target_precisions"] = {1.0, -1.0};
  expect_error(s, "suite.target_precisions must hold positive precisions");
  s = grid_suite();
  s["targets"] = {1.0};
  expect_error(s, "either 'targets' or 'target_precisions'");
}

TEST(Seeds, DependOnIdentityOnly) {
  const auto a = derive_run_seed(1, "sphere-10", "abc", 0);
  EXPECT_EQ(a, derive_run_seed(1, "sphere-10", "abc", 0));
  EXPECT_NE(a, derive_run_seed(2, "sphere-10", "abc", 0));
  EXPECT_NE(a, derive_run_seed(1, "sphere-10", "abc", 1));
  EXPECT_NE(a, derive_run_seed(1, "sphere-10", "de", 0));
  EXPECT_NE(a, derive_run_seed(1, "sphere-1", "0abc", 0));  // separator prevents aliasing
  // Pinned values, computed independently by the Python snippet in
  // harness/README.md ("Per-run seeds"): changing the derivation would
  // silently change every stored result.
  EXPECT_EQ(derive_run_seed(0, "p", "o", 0), 11142094514995750557ULL);
  EXPECT_EQ(derive_run_seed(20171, "sphere-10", "abc", 7), 2381580442081794661ULL);
}

}  // namespace
}  // namespace optbench
