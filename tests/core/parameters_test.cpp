#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/optimizer.hpp"
#include "../../core/parameters.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"

namespace optbench {

namespace {
std::vector<ParameterSpec> specs() {
  return {ParameterSpec::integer("size", 10, 2, 100, "n"),
          ParameterSpec::real("rate", 0.5, 0.0, 1.0, "r"),
          ParameterSpec::choice("mode", {"a", "b"}, "m")};
}
std::string error_of(const nlohmann::json& j) {
  try {
    (void)Parameters::parse("algo", specs(), j);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Parameters, DefaultsFillMissingValues) {
  const auto p = Parameters::parse("algo", specs(), nlohmann::json::object());
  EXPECT_EQ(p.integer("size"), 10);
  EXPECT_DOUBLE_EQ(p.real("rate"), 0.5);
  EXPECT_EQ(p.choice("mode"), "a");
  EXPECT_FALSE(p.given("size"));
}

TEST(Parameters, GivenValuesAreKept) {
  const auto p = Parameters::parse("algo", specs(), {{"size", 3}, {"mode", "b"}});
  EXPECT_EQ(p.integer("size"), 3);
  EXPECT_EQ(p.choice("mode"), "b");
  EXPECT_TRUE(p.given("size"));
}

TEST(Parameters, ErrorsNameTheFieldAndValue) {
  EXPECT_NE(error_of({{"colour", 1}}).find("unknown parameter 'colour'"), std::string::npos);
  EXPECT_NE(error_of({{"size", 1000}}).find("algo.size = 1000 is out of range"), std::string::npos);
  EXPECT_NE(error_of({{"size", 2.5}}).find("algo.size must be an integer"), std::string::npos);
  EXPECT_NE(error_of({{"rate", "fast"}}).find("algo.rate must be a number"), std::string::npos);
  EXPECT_NE(error_of({{"mode", "c"}}).find("algo.mode = 'c' is not one of"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
}

TEST(Registries, UnknownNamesAreRejectedWithTheKnownOnes) {
  try {
    (void)optimizer_registry().make("annealing", {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown optimizer 'annealing'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("abc"), std::string::npos);
  }
  EXPECT_THROW((void)problem_registry().make("spherical", {}), ConfigError);
}

TEST(Registries, OptimiserSpecificChecks) {
  EXPECT_THROW((void)optimizer_registry().make("abc", {{"colony", 21}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("ga", {{"population", 10}, {"elites", 10}}),
               ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("de", {{"population", 3}}), ConfigError);
  EXPECT_THROW((void)optimizer_registry().make("pso", {{"chi", -1}}), ConfigError);
  EXPECT_THROW((void)problem_registry().make("sphere", {{"dimension", 0}}), ConfigError);
}

TEST(Registries, AbcPresetsFollowTheirSources) {
  const auto paper = optimizer_registry().make("abc", {{"preset", "ma2017"}});
  EXPECT_EQ(paper->parameters().at("colony"), 20);
  EXPECT_EQ(paper->parameters().at("limit"), 5);
  EXPECT_EQ(paper->parameters().at("preset"), "ma2017");
  const auto karaboga = optimizer_registry().make("abc", nlohmann::json::object());
  EXPECT_EQ(karaboga->parameters().at("colony"), 40);
  EXPECT_EQ(karaboga->parameters().at("limit"), 0);  // 0 = SN * D
  const auto mixed = optimizer_registry().make("abc", {{"preset", "ma2017"}, {"limit", 9}});
  EXPECT_EQ(mixed->parameters().at("limit"), 9);
}

// The study's presets were called "paper" before they were named after the
// study: old suite files still give the same optimiser, recorded under the
// new name.
TEST(Registries, RetiredPresetNamesStandForTheirSuccessor) {
  for (const char* name : {"abc", "de", "ga", "pso"}) {
    const auto old_name = optimizer_registry().make(name, {{"preset", "paper"}});
    const auto new_name = optimizer_registry().make(name, {{"preset", "ma2017"}});
    EXPECT_EQ(old_name->parameters(), new_name->parameters()) << name;
    EXPECT_EQ(old_name->parameters().at("preset"), "ma2017") << name;
  }
  EXPECT_THROW((void)optimizer_registry().make("de", {{"preset", "papers"}}), ConfigError);
}

// A preset is data: its values are validated against the parameters when
// the entry is made, and fill only what the user did not give.
TEST(Registries, PresetsAreValidatedDataAndGivenValuesWin) {
  const auto bad = [](const char* values) {
    return OptimizerDefinition{"t",
                               "test",
                               {ParameterSpec::choice("preset", {"none", "p"}, "x"),
                                ParameterSpec::real("a", 1.0, 0.0, 2.0, "a")},
                               {},
                               [](const Parameters&, Evaluator&, Rng&) {},
                               {{"p", values}}};
  };
  EXPECT_THROW((void)optimizer_entry(bad(R"({"a": 5})")), ConfigError);
  EXPECT_THROW((void)optimizer_entry(bad(R"({"b": 1})")), ConfigError);
  EXPECT_THROW((void)optimizer_entry(bad("{")), ConfigError);
  const auto entry = optimizer_entry(bad(R"({"a": 0.5})"));
  EXPECT_EQ(entry.make({{"preset", "p"}})->parameters().at("a"), 0.5);
  EXPECT_EQ(entry.make({{"preset", "p"}, {"a", 1.5}})->parameters().at("a"), 1.5);
  EXPECT_EQ(entry.make(nlohmann::json::object())->parameters().at("a"), 1.0);
}

}  // namespace optbench
