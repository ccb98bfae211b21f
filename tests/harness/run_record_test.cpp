// The run record: RunResult kept whole inside RunRecord (failure counts
// included) through the one to_json/from_json, the "controller" block of
// problems that describe a designed controller, readers of files written
// before failure_counts and budget.target existed, and suites holding parsed
// JSON with short error messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/problem.hpp"
#include "../../harness/job_list.hpp"
#include "../../harness/run_record.hpp"
#include "../../harness/runner.hpp"
#include "../../harness/suite.hpp"

namespace optbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A problem whose describe() is chosen by the test.
class DescribedProblem final : public Problem {
 public:
  enum class Kind { controller, plain, throws };
  explicit DescribedProblem(Kind kind) : kind_(kind) {}
  [[nodiscard]] std::string name() const override { return "described"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(2, -1.0), Vector::Constant(2, 1.0)};
  }
  [[nodiscard]] double evaluate(const VectorRef& x) const override { return x.squaredNorm(); }
  [[nodiscard]] json describe(const VectorRef& x) const override {
    switch (kind_) {
      case Kind::controller: return {{"outcome", "ok"}, {"K", {{x(0), x(1)}}}, {"f", evaluate(x)}};
      case Kind::plain: return {{"f", evaluate(x)}};  // no outcome: not a design
      case Kind::throws: throw std::runtime_error("cannot describe");
    }
    return nullptr;
  }

 private:
  Kind kind_;
};

RunResult sample_result() {
  RunResult r;
  r.best_x = Vector::LinSpaced(3, -0.5, 0.25);
  r.best_value = 0.3125;
  r.evaluations = 120;
  r.iterations = 6;
  r.stop_reason = StopReason::target;
  r.failed_evaluations = 7;
  r.first_failure = "exception: boom";
  r.failure_counts.exceptions = 3;
  r.failure_counts.not_a_number = 2;
  r.failure_counts.infinite = 1;
  r.failure_counts.time_limit = 1;
  return r;
}

RunRecord sample_record() {
  RunRecord r;
  r.suite = "s";
  r.problem_label = r.problem_name = "sphere";
  r.problem_options = {{"dimension", 3}};
  r.optimizer_label = r.optimizer_name = "de";
  r.optimizer_parameters = {{"F", 0.5}};
  r.optimizer_effective = {{"F", 0.5}, {"CR", 0.9}};
  r.build = {{"version", "test"}};
  r.run = 2;
  r.seed = 77;
  r.budget_evaluations = 120;
  r.result = sample_result();
  r.wall_seconds = 0.25;
  r.trace.evaluations = {1, 50, 120};
  r.trace.best = {3.0, 1.0, 0.3125};
  r.trace.iterations = {1, 6};
  r.trace.iteration_evaluations = {20, 120};
  r.trace.iteration_best = {2.0, 0.3125};
  return r;
}

TEST(RunRecord, RunResultRoundTripsWholeWithFailureCounts) {
  const RunRecord r = sample_record();
  const json d = run_record_to_json(r);
  // The file's "result" is run_result_to_json plus the wall time.
  json expected = run_result_to_json(r.result);
  expected["wall_seconds"] = 0.25;
  EXPECT_EQ(d.at("result"), expected);
  EXPECT_EQ(d.at("result").at("failure_counts"),
            json({{"exceptions", 3}, {"not_a_number", 2}, {"infinite", 1}, {"time_limit", 1}}));
  EXPECT_EQ(d.at("result").at("stop_reason"), "target");
  EXPECT_FALSE(d.contains("controller"));  // none for this record
  const RunRecord back = run_record_from_json(json::parse(d.dump()));
  EXPECT_EQ(back.result.best_x, r.result.best_x);
  EXPECT_EQ(back.result.best_value, r.result.best_value);
  EXPECT_EQ(back.result.evaluations, 120);
  EXPECT_EQ(back.result.iterations, 6);
  EXPECT_EQ(back.result.stop_reason, StopReason::target);
  EXPECT_EQ(back.result.failed_evaluations, 7);
  EXPECT_EQ(back.result.first_failure, "exception: boom");
  EXPECT_EQ(back.result.failure_counts.exceptions, 3);
  EXPECT_EQ(back.result.failure_counts.not_a_number, 2);
  EXPECT_EQ(back.result.failure_counts.infinite, 1);
  EXPECT_EQ(back.result.failure_counts.time_limit, 1);
  EXPECT_EQ(back.problem_options, r.problem_options);
  EXPECT_EQ(back.optimizer_parameters, r.optimizer_parameters);
  EXPECT_EQ(back.optimizer_effective, r.optimizer_effective);
  EXPECT_EQ(back.build, r.build);
  EXPECT_FALSE(back.budget_target);
  EXPECT_TRUE(back.controller.is_null());
  // Serialising what was read gives the same document.
  EXPECT_EQ(run_record_to_json(back), d);
}

TEST(RunRecord, FilesWithoutFailureCountsOrTargetStillRead) {
  json d = run_record_to_json(sample_record());
  d["result"].erase("failure_counts");
  d["per_iteration"].erase("iterations");
  d["budget"].erase("max_evaluation_seconds");
  const RunRecord back = run_record_from_json(d);
  EXPECT_EQ(back.result.failed_evaluations, 7);
  EXPECT_EQ(back.result.failure_counts.total(), 0);  // unknown breakdown: zeros
  EXPECT_EQ(back.trace.iterations, (std::vector<std::int64_t>{1, 2}));
}

// A run file is read within the limits of every outside JSON
// (core/json_input.hpp): a repeated key is refused, never "last key wins".
TEST(RunRecord, FilesWithARepeatedKeyOrTooDeepAreNotRead) {
  const fs::path dir = fs::temp_directory_path() / "optbench_run_record_limits";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "run-0002.json";
  write_run_record(path, sample_record());
  std::string why;
  ASSERT_TRUE(read_run_record(path, &why)) << why;
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(text.front(), '{');
  std::ofstream(path) << "{\"seed\": 78, " << text.substr(1);
  EXPECT_FALSE(read_run_record(path, &why));
  EXPECT_NE(why.find("duplicate key 'seed'"), std::string::npos) << why;
  EXPECT_NE(why.find("run file"), std::string::npos) << why;
  std::ofstream(path) << std::string(200, '[') << std::string(200, ']');
  EXPECT_FALSE(read_run_record(path, &why));
  EXPECT_NE(why.find("nested deeper"), std::string::npos) << why;
  fs::remove(path);
  EXPECT_FALSE(read_run_record(path, &why));
  EXPECT_EQ(why, "absent");
  fs::remove_all(dir);
}

TEST(RunRecord, InconsistentOrUnknownResultFieldsAreRejected) {
  json d = run_record_to_json(sample_record());
  d["result"]["failure_counts"]["exceptions"] = 4;  // sum 8, failed_evaluations 7
  EXPECT_THROW((void)run_record_from_json(d), std::runtime_error);
  d = run_record_to_json(sample_record());
  d["result"]["stop_reason"] = "tired";
  try {
    (void)run_record_from_json(d);
    FAIL() << "an unknown stop reason must be rejected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("tired"), std::string::npos) << e.what();
  }
  EXPECT_THROW(stop_reason_from_string("observers"), std::runtime_error);
  for (StopReason s :
       {StopReason::budget, StopReason::iterations, StopReason::target, StopReason::observer})
    EXPECT_EQ(stop_reason_from_string(to_string(s)), s);
}

TEST(RunRecord, TargetIsWrittenOnlyWhenSet) {
  RunRecord r = sample_record();
  EXPECT_FALSE(run_record_to_json(r).at("budget").contains("target"));
  r.budget_target = 1e-3;
  const json d = run_record_to_json(r);
  EXPECT_EQ(d.at("budget").at("target"), 1e-3);
  EXPECT_EQ(run_record_from_json(d).budget_target, 1e-3);
}

// A problem with a known optimum.
class ShiftedSphere final : public Problem {
 public:
  [[nodiscard]] std::string name() const override { return "shifted"; }
  [[nodiscard]] Bounds bounds() const override {
    return {Vector::Constant(3, -1.0), Vector::Constant(3, 1.0)};
  }
  [[nodiscard]] double evaluate(const VectorRef& x) const override { return x.squaredNorm() - 2.5; }
  [[nodiscard]] std::optional<double> known_optimum() const override { return -2.5; }
};

TEST(RunRecord, KnownOptimumGivesFOptAndPrecisionInTheResult) {
  RunRecord r = sample_record();
  const RunResult result = sample_result();
  store_result(r, result, r.trace, ShiftedSphere());
  EXPECT_EQ(r.f_opt, -2.5);
  const json d = run_record_to_json(r);
  EXPECT_EQ(d.at("result").at("f_opt"), -2.5);
  EXPECT_EQ(d.at("result").at("precision").get<double>(), result.best_value + 2.5);
  EXPECT_EQ(d.at("result").at("best_value").get<double>(), result.best_value);  // unchanged
  EXPECT_EQ(run_record_from_json(d).f_opt, -2.5);
  EXPECT_EQ(run_record_to_json(run_record_from_json(d)), d);
  // optimize prints the same object.
  EXPECT_EQ(run_result_to_json(result, -2.5).at("precision"), d.at("result").at("precision"));
  // No known optimum: neither field, and files without them read as unknown.
  store_result(r, result, r.trace, DescribedProblem(DescribedProblem::Kind::plain));
  EXPECT_FALSE(r.f_opt);
  const json plain = run_record_to_json(r);
  EXPECT_FALSE(plain.at("result").contains("f_opt"));
  EXPECT_FALSE(plain.at("result").contains("precision"));
  EXPECT_FALSE(run_record_from_json(plain).f_opt);
}

TEST(RunRecord, ControllerBlockHoldsTheDescriptionOfTheBestDesign) {
  RunRecord r = sample_record();
  RunResult result = sample_result();
  result.best_x = Vector::LinSpaced(2, 0.5, -0.25);
  const DescribedProblem controller(DescribedProblem::Kind::controller);
  store_result(r, result, r.trace, controller);
  EXPECT_EQ(r.result.best_x, result.best_x);
  ASSERT_TRUE(r.controller.is_object());
  EXPECT_EQ(r.controller, controller.describe(result.best_x));
  const json d = run_record_to_json(r);
  ASSERT_TRUE(d.contains("controller"));
  EXPECT_EQ(d.at("controller").at("K"), json({{0.5, -0.25}}));
  EXPECT_EQ(run_record_from_json(d).controller, r.controller);

  // A description without an outcome is not a controller; one that throws is none.
  store_result(r, result, r.trace, DescribedProblem(DescribedProblem::Kind::plain));
  EXPECT_TRUE(r.controller.is_null());
  EXPECT_FALSE(run_record_to_json(r).contains("controller"));
  store_result(r, result, r.trace, DescribedProblem(DescribedProblem::Kind::throws));
  EXPECT_TRUE(r.controller.is_null());
  // Failed runs carry no controller.
  r.controller = {{"outcome", "ok"}};
  r.failed = true;
  r.error = "boom";
  EXPECT_FALSE(run_record_to_json(r).contains("controller"));
}

TEST(RunRecord, SuiteRunsOfControlProblemsCarryTheController) {
  const char* source = std::getenv("OPTBENCH_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "OPTBENCH_SOURCE_DIR (set by ctest) names the source tree";
  json document = json::parse(R"({
    "name": "control", "master_seed": 3, "runs": 1, "budget": {"evaluations": 60},
    "problems": [{"label": "lqi", "name": "lqi-tuning"},
                 {"label": "sphere-2", "name": "sphere", "options": {"dimension": 2}}],
    "optimizers": [{"label": "de", "name": "de"}]
  })");
  document["problems"][0]["options"] = {
      {"plant", (fs::path(source) / "models" / "plants" / "dc-motor-position.json").string()}};
  const Suite suite = parse_suite(document);
  const fs::path dir = fs::temp_directory_path() / "optbench_run_record_test_control";
  fs::remove_all(dir);
  RunnerOptions options;
  options.threads = 1;
  options.quiet = true;
  ASSERT_EQ(run_suite(suite, dir, options).completed, 2);
  const auto lqi = read_run_record(run_file_path(dir, "lqi", "de", 0));
  ASSERT_TRUE(lqi);
  ASSERT_TRUE(lqi->controller.is_object());
  EXPECT_TRUE(lqi->controller.contains("outcome"));
  EXPECT_TRUE(lqi->controller.contains("weights"));
  const auto sphere = read_run_record(run_file_path(dir, "sphere-2", "de", 0));
  ASSERT_TRUE(sphere);
  EXPECT_TRUE(sphere->controller.is_null());
  fs::remove_all(dir);
}

TEST(SuiteJson, OptionsAndParametersAreKeptAsParsedJson) {
  const Suite suite = parse_suite(json::parse(R"({
    "name": "parsed", "master_seed": 1, "runs": 1, "budget": {"evaluations": 10},
    "problems": [{"label": "s", "name": "sphere", "options": {"dimension": 4}}],
    "optimizers": [{"label": "de", "name": "de", "parameters": {"F": 0.7}}]
  })"));
  EXPECT_EQ(suite.problems[0].options, json({{"dimension", 4}}));
  EXPECT_EQ(suite.optimizers[0].parameters, json({{"F", 0.7}}));
  const json canonical = suite_to_json(suite);
  EXPECT_EQ(canonical.at("problems")[0].at("options"), suite.problems[0].options);
  EXPECT_EQ(parse_suite(canonical).optimizers[0].parameters, suite.optimizers[0].parameters);
}

// A suite entry can be megabytes of text: messages quote a short prefix.
TEST(SuiteJson, ErrorMessagesNeverDumpAWholeEntry) {
  const std::string huge(200000, 'x');
  const auto message_of = [](const json& document) -> std::string {
    try {
      (void)parse_suite(document);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  json base = json::parse(R"({
    "name": "big", "master_seed": 1, "runs": 1, "budget": {"evaluations": 10},
    "problems": [{"label": "s", "name": "sphere"}],
    "optimizers": [{"label": "de", "name": "de"}]
  })");
  std::vector<json> bad;
  json d = base;
  d["problems"] = huge;  // not an array
  bad.push_back(d);
  d = base;
  d["problems"][0]["options"] = json::array({huge, huge});  // not an object
  bad.push_back(d);
  d = base;
  d["problems"][0]["label"] = huge;  // not a valid label
  bad.push_back(d);
  d = base;
  d["problems"][0]["grid"] = {{"dimension", huge}};  // not an array of values
  bad.push_back(d);
  d = base;
  d["optimizers"] = json::object({{"de", huge}});
  bad.push_back(d);
  d = base;
  d["runs"] = huge;
  bad.push_back(d);
  for (const json& document : bad) {
    const std::string message = message_of(document);
    EXPECT_FALSE(message.empty());
    EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
    EXPECT_NE(message.find("suite."), std::string::npos) << message.substr(0, 400);
  }
}

}  // namespace
}  // namespace optbench
