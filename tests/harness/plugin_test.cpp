// The plugin loader: a plugin's entries join the registries and run like
// built-in ones; a wrong ABI, a library without the entry point, a missing
// file and a second registration of a name are ConfigErrors naming the field.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/optimizer.hpp"
#include "../../core/plugin.hpp"
#include "../../harness/plugin.hpp"
#include "../../harness/report.hpp"
#include "../../harness/suite.hpp"
#include "../../optimizers/registry.hpp"
#include "../../problems/registry.hpp"
#include "../../problems/report_sections.hpp"
#include "tests/support/config_error.hpp"
#include "tests/support/quiet_suite.hpp"
#include "tests/support/text_file.hpp"

namespace optbench {
namespace {

using optbench::testing::config_error_of;

TEST(Plugins, EntriesJoinTheRegistriesAndRunDeterministically) {
  const LoadedPlugin& plugin = load_plugin(OPTBENCH_TEST_GOOD_PLUGIN, "--plugin");
  EXPECT_EQ(plugin.name, "test-good");
  EXPECT_EQ(plugin.optimizers, std::vector<std::string>{"test-plugin-sampler"});
  EXPECT_EQ(plugin.problems, std::vector<std::string>{"test-plugin-sphere"});
  ASSERT_TRUE(optimizer_registry().contains("test-plugin-sampler"));
  EXPECT_NE(optimizer_registry().find("test-plugin-sampler").origin.find("test-good"),
            std::string::npos);
  // Loading the same file again is a no-op.
  EXPECT_EQ(&load_plugin(OPTBENCH_TEST_GOOD_PLUGIN, "--plugin"), &plugin);

  const auto problem = problem_registry().make("test-plugin-sphere", nlohmann::json::object());
  for (const std::string name : {"test-plugin-sampler", "de"}) {
    const auto optimizer = optimizer_registry().make(name, nlohmann::json::object());
    const RunResult a = optimize(*optimizer, *problem, Termination{500, {}, {}}, 7);
    const RunResult b = optimize(*optimizer, *problem, Termination{500, {}, {}}, 7);
    EXPECT_EQ(a.evaluations, 500) << name;
    EXPECT_EQ(a.best_value, b.best_value) << name;
    EXPECT_EQ(a.best_x, b.best_x) << name;
    EXPECT_TRUE(problem->bounds().contains(a.best_x)) << name;
  }
}

// A plugin's report section joins the report's sections and writes its
// Markdown into report.md of a suite with the plugin's problem.
TEST(Plugins, AReportSectionOfAPluginIsInTheReport) {
  const LoadedPlugin& plugin = load_plugin(OPTBENCH_TEST_GOOD_PLUGIN, "--plugin");
  EXPECT_EQ(plugin.report_sections, std::vector<std::string>{"test-plugin"});
  const auto& sections = report_sections();
  EXPECT_TRUE(std::any_of(sections.begin(), sections.end(),
                          [](const ReportSection& s) { return s.name == "test-plugin"; }));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("optbench-plugin-report-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const Suite suite = parse_suite(nlohmann::json::parse(R"({
    "name": "plugin-report", "master_seed": 1, "runs": 2, "budget": {"evaluations": 60},
    "problems": [{"label": "shifted", "name": "test-plugin-sphere"}],
    "optimizers": [{"name": "test-plugin-sampler"}, {"name": "de"}]})"));
  testing::run_quiet_suite(suite, dir);
  ReportOptions options;
  options.plots = false;
  const ReportOutcome outcome = write_report(dir, options);
  const std::string markdown = testing::read_text(outcome.markdown);
  EXPECT_NE(markdown.find("## From the test plugin"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("`shifted` is the plugin's problem."), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Plugins, AnotherAbiIsRefusedNamingBoth) {
  const std::string m = config_error_of(
      [] { (void)load_plugin(OPTBENCH_TEST_WRONG_ABI_PLUGIN, "suite.plugins[0]"); });
  EXPECT_NE(m.find("suite.plugins[0]"), std::string::npos) << m;
  EXPECT_NE(m.find("optbench ABI " + std::to_string(kPluginAbi + 1)), std::string::npos) << m;
  EXPECT_NE(m.find("this optbench has optbench ABI " + std::to_string(kPluginAbi)),
            std::string::npos)
      << m;
  EXPECT_FALSE(optimizer_registry().contains("test-wrong-abi"));
}

TEST(Plugins, NotAPluginMissingFileAndTakenNamesAreConfigErrors) {
  std::string m =
      config_error_of([] { (void)load_plugin(OPTBENCH_TEST_NOT_A_PLUGIN, "--plugin"); });
  EXPECT_NE(m.find("is not an optbench plugin"), std::string::npos) << m;
  m = config_error_of([] { (void)load_plugin("/nonexistent/libnothing.so", "--plugin"); });
  EXPECT_NE(m.find("--plugin: plugin '/nonexistent/libnothing.so' is not a file"),
            std::string::npos)
      << m;
  m = config_error_of([] {
    RegistryEntry<Optimizer> again = optimizer_registry().find("de");
    again.origin = "a test";
    register_optimizer(std::move(again));
  });
  EXPECT_NE(m.find("'de' is already registered (by built-in)"), std::string::npos) << m;
}

// A copy cut short (a full disk) is a ConfigError from the ELF check, not
// SIGBUS in the system loader; so is a file that is no ELF file at all.
TEST(Plugins, TruncatedCopiesAreConfigErrorsNotCrashes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("optbench-truncated-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream in(OPTBENCH_TEST_GOOD_PLUGIN, std::ios::binary);
  const std::string image((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(image.size(), 4096u);
  const std::size_t sizes[] = {0, 3, 40, 64, 200, 4096, image.size() / 2, image.size() - 1};
  for (const std::size_t size : sizes) {
    const auto copy = dir / ("cut-" + std::to_string(size) + ".so");
    std::ofstream(copy, std::ios::binary).write(image.data(), static_cast<std::streamsize>(size));
    const std::string m = config_error_of([&] { (void)load_plugin(copy, "--plugin"); });
    EXPECT_NE(m.find("--plugin: plugin '" + copy.string() + "' is not a loadable shared object"),
              std::string::npos)
        << size << " bytes: " << m;
  }
  const auto text = dir / "text.so";
  std::ofstream(text) << "not an ELF file\n";
  EXPECT_NE(
      config_error_of([&] { (void)load_plugin(text, "--plugin"); }).find("no ELF magic number"),
      std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace optbench
