// Outside JSON and numbers: depth, size and duplicate-key limits, messages
// that quote only a prefix, decimal-only locale-free numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../harness/json_io.hpp"
#include "../../harness/suite.hpp"
#include "tests/support/config_error.hpp"

namespace optbench {
namespace {

using optbench::testing::config_error_of;

TEST(JsonIo, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(60000, '[') + std::string(60000, ']');
  const std::string message = config_error_of([&] { (void)parse_json_text("--params", deep); });
  EXPECT_NE(message.find("--params"), std::string::npos) << message;
  EXPECT_NE(message.find("nested deeper than"), std::string::npos) << message;
  EXPECT_LT(message.size(), 600u) << "message quotes the whole input";
  // Up to the limit is fine.
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW((void)parse_json_text("--params", ok));
}

TEST(JsonIo, DuplicateKeysAreAnError) {
  const std::string message =
      config_error_of([] { (void)parse_json_text("--params", R"({"F": 0.5, "F": 0.9})"); });
  EXPECT_NE(message.find("duplicate key 'F'"), std::string::npos) << message;
  // Same key in different objects is fine.
  EXPECT_NO_THROW((void)parse_json_text("x", R"({"a": {"F": 1}, "b": {"F": 2}})"));
}

TEST(JsonIo, InvalidJsonMessageIsTruncated) {
  const std::string big = "{\"description\": \"" + std::string(100000, 'x');
  const std::string message =
      config_error_of([&] { (void)parse_json_text("--problem-options", big); });
  EXPECT_NE(message.find("is not valid JSON"), std::string::npos) << message;
  EXPECT_LT(message.size(), 600u);
}

TEST(JsonIo, FileSizeLimit) {
  const std::string message =
      config_error_of([] { (void)read_text_file("suite file", "/dev/zero", 1 << 20); });
  EXPECT_NE(message.find("larger than the limit"), std::string::npos) << message;
  EXPECT_NE(
      config_error_of([] { (void)read_text_file("f", "/nonexistent/x.json"); }).find("cannot open"),
      std::string::npos);
}

TEST(JsonIo, SuiteFilesUseTheLimits) {
  const auto dir = std::filesystem::temp_directory_path() / "optbench_json_io_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "deep.json") << std::string(60000, '[');
    std::ofstream(dir / "dup.json") << R"({"name": "a", "name": "b"})";
  }
  EXPECT_NE(
      config_error_of([&] { (void)load_suite_file(dir / "deep.json"); }).find("nested deeper"),
      std::string::npos);
  EXPECT_NE(config_error_of([&] {
              (void)load_suite_file(dir / "dup.json");
            }).find("duplicate key 'name'"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(JsonIo, NumbersAreDecimalOnly) {
  EXPECT_EQ(parse_finite_number("--x", "3"), 3.0);
  EXPECT_EQ(parse_finite_number("--x", "-0.5"), -0.5);
  EXPECT_EQ(parse_finite_number("--x", "+1e-3"), 1e-3);
  for (const char* bad : {"0x3", "0X1p3", "inf", "nan", " 1", "1 ", "1,5", "+-1", "++1", "+", "-",
                          "1e400", "abc", ""})
    EXPECT_THROW((void)parse_finite_number("--x", bad), ConfigError) << bad;
  EXPECT_EQ(parse_number_list("--x", "3,3,-1.5"), (std::vector<double>{3, 3, -1.5}));
  EXPECT_THROW((void)parse_number_list("--x", "0x3,1"), ConfigError);
}

}  // namespace
}  // namespace optbench

namespace optbench {
namespace {
TEST(JsonIo, UnsignedIntegersNeverWrap) {
  EXPECT_EQ(parse_unsigned("--seed", "0"), 0u);
  EXPECT_EQ(parse_unsigned("--seed", "18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"-1", "18446744073709551616", "0x3", "1.5", "", " 1", "+1"})
    EXPECT_THROW((void)parse_unsigned("--seed", bad), ConfigError) << bad;
  EXPECT_THROW((void)parse_unsigned("--budget", "0", 1, 1ull << 40), ConfigError);
  const std::string m = config_error_of(
      [] { (void)parse_unsigned("--budget", "99999999999999999999999", 1, 1ull << 40); });
  EXPECT_NE(m.find("--budget"), std::string::npos) << m;
}
}  // namespace
}  // namespace optbench

namespace optbench {
namespace {
TEST(JsonIo, SuiteFilesAcceptSchemaAndComments) {
  const std::string text = R"({
    "$schema": "optbench-suite.schema.json", "_comment": "top-level note",
    "name": "t", "master_seed": 1, "runs": 1, "budget": {"evaluations": 100, "_comment": "x"},
    "problems": [{"label": "s", "name": "sphere", "options": {"dimension": 2}, "_comment": "y"}],
    "optimizers": [{"label": "de", "name": "de"}]})";
  const Suite suite = parse_suite(parse_json_text("suite", text), ".");
  EXPECT_EQ(suite.name, "t");
  // Other unknown keys are still errors, and a huge key is quoted short.
  const std::string bad = R"({"name": "t", ")" + std::string(5000, 'k') + R"(": 1})";
  const std::string m =
      config_error_of([&] { (void)parse_suite(parse_json_text("suite", bad), "."); });
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m.substr(0, 300);
  EXPECT_LT(m.size(), 600u);
}
}  // namespace
}  // namespace optbench
