// The registered problem "helicopter": options, model files, determinism
// across thread counts.
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "../../../core/errors.hpp"
#include "../../../core/evaluator.hpp"
#include "../../../core/rng.hpp"
#include "../../../problems/helicopter/problem.hpp"
#include "../../../problems/registry.hpp"

namespace {
using namespace optbench;

std::string source_dir() {
  const char* dir = std::getenv("OPTBENCH_SOURCE_DIR");
  return dir ? dir : OPTBENCH_TEST_SOURCE_DIR;
}

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("optbench-heli-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// Expects a ConfigError whose message contains `needle`.
template <class F>
void expect_config_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected ConfigError mentioning '" << needle << "'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(HelicopterProblem, RegisteredWithBoxAndOptions) {
  const auto problem = problem_registry().make("helicopter", nlohmann::json::object());
  EXPECT_EQ(problem->name(), "helicopter");
  const Bounds b = problem->bounds();
  ASSERT_EQ(b.dimension(), 8);
  EXPECT_TRUE((b.lower.array() == -2.0).all());
  EXPECT_TRUE((b.upper.array() == 4.0).all());
  Eigen::VectorXd z(8);
  z << 3, 3, 3, 0, 0, 0, 0, 0;
  const double f = problem->evaluate(z);
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_LT(f, 1e6);
  // l1 = 0 leaves only the effort term, l2 = 0 only the ITAE term.
  const auto itae_only = problem_registry().make("helicopter", {{"l2", 0.0}});
  const auto effort_only = problem_registry().make("helicopter", {{"l1", 0.0}});
  EXPECT_NEAR(itae_only->evaluate(z) + effort_only->evaluate(z), f, 1e-12 * f);
  expect_config_error([] { (void)problem_registry().make("helicopter", {{"speed", 1}}); }, "speed");
  expect_config_error(
      [] {
        (void)problem_registry().make("helicopter", {{"model", "/nonexistent/model.json"}});
      },
      "/nonexistent/model.json");
}

TEST(HelicopterProblem, ShippedModelFileIsTheBuiltInModel) {
  const std::string path = source_dir() + "/models/mettler-r50.json";
  const heli::Model loaded = heli::load_model_file(path);
  const heli::Model builtin = heli::mettler_r50();
  for (std::size_t i = 0; i < heli::parameter_names.size(); ++i)
    EXPECT_EQ(loaded.values[i], builtin.values[i]) << heli::parameter_names[i];
  EXPECT_NE(loaded.source.find("re-typed"), std::string::npos);
  const auto from_file = problem_registry().make("helicopter", {{"model", path}});
  const auto from_builtin = problem_registry().make("helicopter", nlohmann::json::object());
  Eigen::VectorXd z = Eigen::VectorXd::Constant(8, 0.5);
  EXPECT_EQ(from_file->evaluate(z), from_builtin->evaluate(z));
}

TEST(HelicopterProblem, ModelLoaderNamesTheBadParameter) {
  const nlohmann::json good = heli::model_to_json(heli::mettler_r50());
  {
    nlohmann::json doc = good;
    doc["parameters"].erase("M_a");
    expect_config_error([&] { (void)heli::model_from_json(doc, "test"); },
                        "test: model.parameters.M_a is required but missing");
  }
  {
    nlohmann::json doc = good;
    doc["parameters"]["Q_x"] = 1.0;
    expect_config_error([&] { (void)heli::model_from_json(doc, "test"); },
                        "test: model.parameters: unknown parameter 'Q_x'");
  }
  {
    nlohmann::json doc = good;
    doc["parameters"]["L_b"]["value"] = std::numeric_limits<double>::infinity();
    expect_config_error([&] { (void)heli::model_from_json(doc, "test"); }, "L_b");
  }
  {
    nlohmann::json doc = good;
    doc["parameters"]["L_b"]["unit"] = "deg/s^2";  // a unit other than the model's
    expect_config_error([&] { (void)heli::model_from_json(doc, "test"); },
                        "test: model.parameters.L_b.unit = \"deg/s^2\", expected \"1/s^2\"");
  }
  {
    nlohmann::json doc = good;
    doc["parameters"]["Z_col"]["value"] = "fast";
    expect_config_error([&] { (void)heli::model_from_json(doc, "test"); },
                        "test: model.parameters.Z_col.value must be a number, got \"fast\"");
  }
  const std::string path = temporary_path("bad.json");
  write(path, "{\"parameters\": {\"X_u\": ");
  expect_config_error([&] { (void)heli::load_model_file(path); }, path);
  // A number JSON cannot represent as a double is rejected too.
  std::string text = good.dump();
  const auto at = text.find("\"N_r\"");
  ASSERT_NE(at, std::string::npos);
  const auto value_at = text.find("\"value\":", at) + 8;
  const auto end = text.find_first_of(",}", value_at);
  text.replace(value_at, end - value_at, "1e999");
  write(path, text);
  EXPECT_THROW((void)heli::load_model_file(path), ConfigError);
  std::filesystem::remove(path);
}

TEST(HelicopterProblem, FixedPointsKeepTheirValuesBitForBit) {
  // F at two fixed points as recorded (AVX-512 build, GCC 12) before
  // lqi-tuning's effort moved to u - u_ss: the helicopter's integrating plant
  // has u_ss = 0 and its F must not move by a bit. Other builds differ from
  // these at rounding level (control/README.md, "Bits across kernel sets").
  const auto problem = problem_registry().make("helicopter", nlohmann::json::object());
  Eigen::VectorXd a(8), b(8);
  a << 3.2, 3.0, 2.5, -0.5, 1.0, 1.2, 2.0, 0.3;
  b << 3, 3, 3, 0, 0, 0, 0, 0;
  const double fa = 0x1.3b9dbdb438641p+2, fb = 0x1.b892d435c09d6p+3;
#if defined(__AVX512F__) && defined(__GNUC__) && __GNUC__ == 12 && !defined(__clang__)
  EXPECT_EQ(problem->evaluate(a), fa);
  EXPECT_EQ(problem->evaluate(b), fb);
#else
  EXPECT_NEAR(problem->evaluate(a), fa, 1e-12 * fa);
  EXPECT_NEAR(problem->evaluate(b), fb, 1e-12 * fb);
#endif
}

TEST(HelicopterProblem, BitIdenticalAcrossThreadCounts) {
  const auto problem = problem_registry().make("helicopter", nlohmann::json::object());
  Rng rng(2024);
  Population colony(8, 48);
  for (Eigen::Index j = 0; j < colony.cols(); ++j)
    for (Eigen::Index i = 0; i < 8; ++i) colony(i, j) = rng.uniform(-2.0, 4.0);
  Eigen::VectorXd serial, single, pair;
  for (Eigen::Index j = 0; j < colony.cols(); ++j) {
    serial.conservativeResize(j + 1);
    serial(j) = problem->evaluate(colony.col(j));
  }
  auto batch = [&](int threads, Eigen::VectorXd& values) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    Termination termination;
    termination.max_evaluations = colony.cols();
    Evaluator evaluator(*problem, termination, {});
    evaluator.evaluate(colony, values);
  };
  batch(1, single);
  batch(2, pair);
  ASSERT_EQ(single.size(), colony.cols());
  for (Eigen::Index j = 0; j < colony.cols(); ++j) {
    EXPECT_EQ(single(j), serial(j)) << "candidate " << j;
    EXPECT_EQ(pair(j), serial(j)) << "candidate " << j;
  }
}

}  // namespace
